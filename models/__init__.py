"""The model files (planar serial chains), as package data: read by derive/, shipped with the wheel."""
