# Small configuration for CI's real run, over config/config.yaml (which the Snakefile loads
# first; keys given here override it one by one): another seed, a much smaller motion cohort.
seed: 7

synthetic:
  hrc:
    within_subject_correlation: 0.3
  motion:
    individuals_per_condition: 3
    dyads_per_condition: 3

bayes_estimation:
  draws: 300
  tune: 300

chapter4:
  profiles:
    quick: {evaluations: 48, population: 6}
  recovery:
    sets: 2
    participants: 4

closed_loop:
  participants: 4
  calibration: {participants: 1, think_s: [0, 12]}  # brackets the target (80 and 582 s a session)
  power: {resamples: 50}

ann:
  profiles:
    quick: {runs: 1, max_epochs: 3, search: {iterations: 2, folds: 2, max_epochs: 2}}
