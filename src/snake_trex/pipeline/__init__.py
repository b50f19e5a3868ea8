"""Running the method: provenance of results, the parallel stage runner, result integrity."""
