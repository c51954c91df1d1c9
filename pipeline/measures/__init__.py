"""Measures derived from validated inputs: per participant, per trial, the fitting input."""
