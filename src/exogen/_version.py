"""exogen's version (semantic versioning 2.0; CHANGELOG.md), one source for the package metadata and --version."""
__version__ = "0.2.0"
