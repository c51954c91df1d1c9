# Small configuration for CI's real run: another seed, the same design.
seed: 7

input:
  hrc: synthetic

synthetic:
  hrc:
    n_participants: 40
    within_subject_correlation: 0.3
    targets: config/synthetic_targets.yaml

analysis:
  alpha: 0.05

reported: data/reported/chapter5.csv
