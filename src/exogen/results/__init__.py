"""Results: performance indices (metrics), a run's signals as tables (tables), the output folder (output)
and the figures (plot)."""
