"""Orchestration: config, schemas, ingest, synthetic cohorts, registry, rendering, rules."""
