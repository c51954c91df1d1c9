"""Chapter 4: scenes from the motion logs, the model fits and their one result type."""
