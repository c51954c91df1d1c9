"""Ingest: the schemas of every input and their validation (docs/real_data.md)."""
