"""Reproduction: printed beside recomputed numbers, derived checks, the ledger."""
