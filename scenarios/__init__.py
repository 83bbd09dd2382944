"""The bundled scenario files (installed as the package exogen.scenarios)."""
