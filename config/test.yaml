# Small configuration for CI's real run: another seed, the same design.
seed: 7

input:
  hrc: synthetic
  interviews: synthetic             # or data/raw/interviews.csv

synthetic:
  hrc:
    n_participants: 40
    within_subject_correlation: 0.3
    targets: config/synthetic_targets.yaml
  interviews:
    agreement: 0.7                     # an assumption: the thesis does not cross Q2 with Q3

analysis:
  alpha: 0.05

reported: data/reported/chapter5.csv
