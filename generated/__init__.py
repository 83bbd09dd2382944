"""GENERATED FILE: written by exogen's derive/ (python -m derive, `make derive`). Do not edit by hand.

The shipped models' generated C and metadata (NAME_meta.py, plain data), as package data.
"""
