"""Orchestration of the reproduction, in wings that follow the data flow (imports point down):

- base modules here: errors, io, config, precision, characters (the 7-segment characters),
  constants (the HRC experiments of Chapters 5-6), motion_study (Chapter 4's participants,
  models and layers), task_geometry, registry, codebase (code fingerprints for the rules);
- ingest/ (schemas, validation), synthetic/ (seeded cohorts), measures/ (derived measures);
- chapter4/ (scenes, fits, the fit result), exhibits/ (tables and figures);
- reproduction/ (comparisons, derived checks, the ledger), report/ (HTML page, summary);
- cli/ (command-line steps: parse, read, call one function, write);
- rules/ (Snakemake), schemas/ (the config schema), the registry of exhibits.
"""
