"""The thesis' tables and figures from the pipeline's metrics (chapter 5)."""
