# Main configuration (validated against pipeline/schemas/config.schema.json).
seed: 20240101

input:
  # "synthetic" builds the embedded calibrated cohort under data/raw/synthetic/;
  # "closed_loop" takes Experiments 1-2 and the car task from the closed-loop sessions (the
  # fitted architecture as the robot), the questionnaires from the calibrated cohort.
  # For real logs give both CSV files (schemas in docs/real_data.md):
  # hrc: {characters: data/raw/hrc_characters.csv, questionnaire: data/raw/questionnaire_items.csv}
  hrc: synthetic
  interviews: synthetic             # or data/raw/interviews.csv
  # Motion logs of Chapter 4: 'synthetic', or one directory per experiment with
  # samples/blocks/picks/participants.parquet (schemas in docs/real_data.md).
  motion: synthetic

synthetic:
  hrc:
    n_participants: 40                 # per experiment, as in Section 5.5
    within_subject_correlation: 0.5    # an assumption: the thesis does not report it
    targets: config/synthetic_targets.yaml
  motion:                              # the human-human experiments, Section 4.4
    individuals_per_condition: 15
    dyads_per_condition: 12
    # Mean adherence to the distance rule per condition, and its shift by dyad style: the
    # simulator sets how well any model can do (assumptions; uninstructed at least as
    # rule-following as Distance, the thesis's ordering).
    adherence: {distance: 0.9, colour_distance: 0.9, uninstructed: 0.92}
    style_adherence: {serial: 0.0, parallel: 0.0}
    parallel_share: {distance: 0.5, colour: 0.25, colour_distance: 0.5, uninstructed: 0.5}
  interviews:
    agreement: 0.7                     # an assumption: the thesis does not cross Q2 with Q3

motion:
  rate_hz: 100                         # Section 4.1: the motion logs' sampling rate (checked)
  downsample: 15                       # Section 4.1: samples kept for fitting, 1 in 15
  # A wrist track (participant and trial) lost for more than `warn` of its samples is named in
  # the report; for more than `reject`, the logs are refused (pipeline/ingest/motion_checks.py).
  lost_share: {warn: 0.1, reject: 0.5}

# Chapter 4 model fits (Sections 4.5-4.8). A profile names the optimiser and its budget:
# "quick" (the default and CI's) IPOP-CMA-ES from the search box's centre, restarting with a
# doubled population when a run converges or stalls; "thorough" the same with the budget the
# shipped reference fits were made with (data/chapter4/reference_fits/); "thesis" the
# thesis's GA (population 200, stop after 50 stall generations).
chapter4:
  profile: quick
  profiles:
    quick: {optimizer: cmaes, evaluations: 500, population: 10, sigma0: 0.3, stall_generations: 20}
    thorough: {optimizer: cmaes, evaluations: 2000, population: 10, sigma0: 0.3, stall_generations: 20}
    thesis: {optimizer: ga, population: 200, max_generations: 1000, stall_generations: 50}
  replicates: 2                        # seeded fits of every model, for the spread over seeds
  threads: 1                           # threads a fit scores its population on (2 for long fits)
  start: null                          # a file of pinned starting parameters (with provenance)
  grid_cell_m: 0.03                    # a 27 x 40 field over the 0.8 x 1.2 m table (assumed)
  train_share: 0.667                   # Section 4.6: two thirds of the participants train
  # Field steps per downsampled sample (one sample is 0.15 s): three let a selective field
  # settle between samples (fits with one step stay near a training error of 0.45, with
  # three 0.38, with six 0.36: docs/chapter4.md).
  substeps: 3
  # Section 4.6: the negotiation layer trains on 3 trials of mainly serial and 3 of mainly
  # parallel (training) dyads; null trains on every trial of the training dyads.
  negotiation_training: {serial: 3, parallel: 3}
  # The search box of every fitted parameter (widths in field cells, tau in field steps). The
  # thesis gives none; each bound is this project's, for the reason beside it. A fitted value
  # on a bound is marked in Table 4.2.
  bounds:
    policy:
      tau: [1.0, 20.0]    # 1: the Euler step's stability (dt = 1); 20 steps: longer than a reach
      h: [-10.0, 0.0]     # a resting level below the threshold, as Eq 4.1's h is
      c_e: [0.0, 40.0]    # local excitation, up to what saturates a peak
      s_e: [0.5, 6.0]     # from the block stimulus's width to 6 cells (18 cm, three blocks)
      c_i: [0.0, 40.0]    # local inhibition, as c_e
      s_i: [1.0, 15.0]    # up to 15 cells (45 cm): half the table's width
      beta: [0.5, 10.0]   # the sigmoid's slope, from nearly linear to nearly a step
      c_gi: [-3.0, 0.0]   # global inhibition (Section 3.1.12: a selection field's)
      s_w: [0.5, 15.0]    # the wrist's width, as s_e, up to the table's half-width
    layer:                # the negotiation fields' tau, h, beta, s_w and their coupling kernel
      tau: [1.0, 20.0]
      h: [-10.0, 0.0]
      c_e: [0.0, 40.0]
      s_e: [0.5, 6.0]
      c_i: [0.0, 40.0]
      s_i: [1.0, 15.0]
      beta: [0.5, 10.0]
      c_gi: [-1.0, 1.0]   # of either sign: the coupling "can either inhibit or excite"
      s_w: [0.5, 15.0]
  # Parameter recovery: synthetic people who decide with a Distance DNF of known parameters
  # (the reference scaled by seeded log-normal factors of log-SD `spread`, one set each, drawn
  # again until the field is selective and decisive on its own cohort), fitted from the
  # search box with `profile`. The reference is such a field, found by drawing around the
  # fitted Distance model (which itself mostly holds none when people decide by it).
  recovery:
    sets: 10
    participants: 5                    # Distance-condition individuals per set (3 train)
    sensory_noise_m: 0.01              # SD of the wrist position a person's field senses
    spread: 0.15
    reference: {tau: 6.2, h: -2.4, c_e: 7.2, s_e: 0.9, c_i: 7.7, s_i: 10.5, beta: 5.6, c_gi: -2.8, s_w: 10.4}
    profile: quick                     # a key of chapter4.profiles

# Section 4.10: the MLP and the LSTM network beside the DNF (Tables 4.4-4.5), on the DNF's
# samples and split. A profile is a budget: "quick" (the default and CI's) a small search and
# few runs, said in the tables' notes; "thesis" the thesis's (500 searched combinations,
# 5 folds, 10 runs). Keras on JAX, CPU (the `ann` extra, which `make` installs).
ann:
  profile: quick
  profiles:
    quick: {runs: 2, max_epochs: 20, search: {iterations: 3, folds: 3, max_epochs: 10}}
    thesis: {runs: 10, max_epochs: 500, search: {iterations: 500, folds: 5, max_epochs: 500}}
  patience: 20                         # epochs without a better validation accuracy
  validation_share: 0.1                # of the training trials, held out for early stopping
  # the MLP's search grid (hidden layers, nodes, L2 penalty, dropout, batch); the thesis's
  # result, h 4, d 64, l2 0.01, dropout 0.2, batch 512, is one of its points
  mlp_space:
    layers: [1, 2, 3, 4]
    nodes: [16, 32, 64, 128]
    l2: [0.0001, 0.001, 0.01]
    dropout: [0.0, 0.1, 0.2, 0.3]
    batch: [128, 256, 512]
  lstm: {units: [50, 50], dense: 64, dropout: 0.25, window: 8, batch: 512}   # the thesis's

# Closed-loop HRC sessions (Chapter 5): the fitted architecture acts as the robot (the
# Colour and Distance integrator and its negotiation layer, replicate 1), beside a
# simulated person and a wizard. Their objective measures are data of the simulation, not
# calibration; every number below is an assumption (the thesis gives no timings).
closed_loop:
  participants: 40                     # per experiment, as in Section 5.5
  car_orders: data/reported/table_6_1_orders.csv  # Chapter 6's car task: its 16 participants' trials
  threads: 2                           # processes the sessions (shares of participants) and the
                                       # calibration's grid run on; the outputs do not depend on it
  human: {adherence: 0.9, wait_for_robot: 0.2, adapt_step: 0.15, notice_robot: 0.5, reset_s: 5.0}
  # The one setting fitted to the thesis (pipeline/synthetic/pace.py): the person's think
  # time before each block, so that this condition's mean session time is the thesis's
  # printed one (Table 5.2's 495.8 s); its first `participants` are simulated at each think
  # time of the grid, the value interpolated. Every other closed-loop number is a prediction.
  calibration: {experiment: exp1, condition: no_negotiation, participants: 10, think_s: [0, 8, 16]}
  robot: {ready_xy: [-0.25, 0.28], speed_m_s: 0.15, min_move_s: 1.0, grasp_s: 2.5, place_s: 2.0, wait_s: 1.0}
  wizard: {delay_s: 0.5, lapse: 0.05}
  # Power for target effects: the thesis's differences, a smallest effect of interest (Cohen's d)
  # and any differences given here in the measure's units, e.g. {exp1/conflicts: -2.0}.
  power: {resamples: 400, n_grid: [10, 20, 40, 80, 160], smallest_d: 0.5, differences: {}}

analysis:
  alpha: 0.05                          # Jarque-Bera significance level (MATLAB default)

# Bayesian comparison of Tables 5.10-5.11 and 6.8-6.9 (Sections 5.8.2, 6.6): the conventions
# the thesis leaves implicit, set to the ones its own numbers settle (docs/statistics.md, "Bayesian
# conventions"; the ledger's section of that name). Table 6.8's conflicts row is reproduced
# digit for digit only by the per-participant means left unscaled, runs 1, and "Model is
# better" = P(model - other > ROPE); that label also fits the order of every Table 5.10 tail.
# The text's "normalised based on the maximum values" stays where no number settles it.
# config/bayes_as_stated.yaml is the text's reading. The ROPEs of the objective measures are
# Table 5.10's; Table 5.11 is not legible, so 0.1 for the Godspeed dimensions is an assumption.
bayes:
  x: negotiation
  normalise: max
  normalise_measures: {conflicts: none}
  runs: 1
  rope: {robot_task_share: 0.1, completion_time: 0.1, conflicts: 0.5, anthropomorphism: 0.1,
         animacy: 0.1, likeability: 0.1, perceived_intelligence: 0.1, perceived_safety: 0.1,
         collaboration: 0.1, interaction: 0.1, robot_perception: 0.1, acting: 0.1}
  lower_is_better: []                 # no measure reads the lower tail as "better"
  # Per thesis table, keys that replace the ones above for that table. Table 5.10's printed
  # tails imply the data it tested (docs/statistics.md, "Bayesian conventions"): the completion times
  # divided by 1000 (implied divisor 1000.25, 996 to 1004 over the printed digits) and the
  # task shares unscaled (1.07, 0.89 to 1.25); a maximum fits neither.
  tables:
    "5.10":
      normalise_measures: {completion_time: fixed, robot_task_share: none, conflicts: none}
      divisor: {completion_time: 1000}

# PyMC estimation beside the baycomp tables (same data, normalisation and ROPE as `bayes`).
bayes_estimation:
  draws: 1000
  tune: 1000
  chains: 2
  target_accept: 0.9
  hdi_prob: 0.95
  normal_likelihood: [conflicts]   # tied count differences defeat a Student-t

reported: data/reported/thesis_numbers.csv
claims: data/reported/claims.yaml   # the headline claims the ledger gives a verdict
