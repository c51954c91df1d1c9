"""Chapter 6's exhibits from the car task's trials."""
