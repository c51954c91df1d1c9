"""Ingest: the schemas of every input and their validation (../DESIGN.md section 3)."""
