# Main configuration (validated against pipeline/schemas/config.schema.json).
seed: 20240101

input:
  # "synthetic" builds the embedded synthetic cohort under data/raw/synthetic/.
  # For real logs give both CSV files (schemas in README, "Using real data"):
  # hrc: {characters: data/raw/hrc_characters.csv, questionnaire: data/raw/questionnaire_items.csv}
  hrc: synthetic
  interviews: synthetic             # or data/raw/interviews.csv

synthetic:
  hrc:
    n_participants: 40                 # per experiment, as in Section 5.5
    within_subject_correlation: 0.5    # an assumption: the thesis does not report it
    targets: config/synthetic_targets.yaml
  interviews:
    agreement: 0.7                     # an assumption: the thesis does not cross Q2 with Q3

analysis:
  alpha: 0.05                          # Jarque-Bera significance level (MATLAB default)

reported: data/reported/chapter5.csv
