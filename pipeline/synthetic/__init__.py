"""Seeded simulators of the experiments: the embedded default input (DESIGN section 6)."""
