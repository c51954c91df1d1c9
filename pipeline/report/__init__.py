"""The HTML report of a run and the console summary that ends it."""
