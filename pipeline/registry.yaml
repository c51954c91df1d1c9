# Registry of every exhibit: one entry a table or figure; rules, targets and the report's
# order come from it. id: output stem under reports/tables/ or reports/figures/;
# builder: a key of pipeline/exhibits/build.py's BUILDERS (tables) or figures.py's FIGURES;
# reported: the table key in data/reported/thesis_numbers.csv ("none": nothing printed);
# caption: the thesis's caption (for figures built from a trial, the figure adds which);
# dataset: measures (per-participant measures, the default), interviews, characters, car or
# reported (counts the thesis prints);
# label: how exhibits the thesis does not number are titled; options: builder arguments
# (precision: the format spec of each printed quantity, keyed as data/reported keys it, by
# column or by measure then statistic: ".Nf" rounds half up, "d" is whole, others are Python
# format specs; as the thesis prints it; CSVs keep all digits. Counts print whole);
# config_section: config sections whose keys are passed to the builder too (conventions
# users may change; {section: [keys]} passes only those keys); seeded: the builder also
# gets the run's seed.
# rule: the Snakemake rule that builds an entry when it is not the generic `table` or
# `figure` rule (Chapter 4's exhibits come from the model fits and the motion logs);
# builder is then the name of the artefact that rule's step builds for the entry (the
# step knows its builders, not the ids: pipeline/registry.py's by_id), and reported is a
# list of table keys. data: none for an exhibit drawn from no data;
# formats: the figure's files (png and pdf unless given).
tables:
  - id: table_motion_cohort
    chapter: "4"
    rule: motion_summary
    builder: cohort
    label: "Motion cohort"
    reported: "none"
    caption: "Motion cohort of the human-human experiments (Sections 4.1-4.4), measured from the logs: per experiment and condition."
  - id: table_motion_demographics
    chapter: "4"
    rule: motion_summary
    builder: demographics
    label: "Motion participants"
    reported: "none"
    caption: "Participants of the human-human experiments beside Section 4.4's summary."
  - id: table_4_1
    chapter: "4"
    rule: chapter4_tables
    builder: policy_accuracy
    reported: ["4.1", "text_4.11"]
    caption: "Performance of the policy models for the individual experiment: accuracy per participant, mean and SD (0-100%), beside two baselines on the same participants."
    # Tables 4.1, 4.3, 4.4 print accuracy as 89.52% and its SD as 3.72
    options: {precision: &accuracy_precision {accuracy: .2f, sd: .2f, seed_sd: .2f, gain: +.2f}}
  - id: table_4_2
    chapter: "4"
    rule: chapter4_tables
    builder: parameters
    reported: ["4.2"]
    caption: "DNF parameters of the fitted models: the individual models and the negotiation layer per dyadic condition (widths in field cells, tau in steps)."
    options: {precision: {parameter: .3f}}  # the thesis's body is not legible: three decimals
  - id: table_4_3
    chapter: "4"
    rule: chapter4_tables
    builder: layer_accuracy
    reported: ["4.3", "text_4.11"]
    caption: "Performance of the system with and without the negotiation layer in the conditions of the dyadic experiment: mean of the dyads' accuracy, SD over the participants; the conflicts each predicts per trial beside the logs' own."
    # the accuracies as Table 4.1's; conflicts per trial are this project's rows: two decimals
    options: {precision: {accuracy: .2f, sd: .2f, seed_sd: .2f, gain: +.2f, conflicts: .2f}}
  - id: table_4_1_reference
    chapter: "4"
    rule: reference_tables
    builder: policy_accuracy
    label: "Table 4.1, reference fits"
    reported: "none"
    caption: "Table 4.1 from the reference fits the project ships (a thorough budget, three seeds): accuracy per participant, mean and SD (0-100%), beside two baselines on the same participants."
    options: {precision: *accuracy_precision}
  - id: table_4_2_reference
    chapter: "4"
    rule: reference_tables
    builder: parameters
    label: "Table 4.2, reference fits"
    reported: "none"
    caption: "Table 4.2 from the reference fits the project ships: the DNF parameters of the individual models and the negotiation layers (widths in field cells, tau in steps)."
    options: {precision: {parameter: .3f}}
  - id: table_4_3_reference
    chapter: "4"
    rule: reference_tables
    builder: layer_accuracy
    label: "Table 4.3, reference fits"
    reported: "none"
    caption: "Table 4.3 from the reference fits the project ships: the system with and without the negotiation layer in the conditions of the dyadic experiment, and the conflicts each predicts."
    options: {precision: {accuracy: .2f, sd: .2f, seed_sd: .2f, gain: +.2f, conflicts: .2f}}
  - id: table_4_4
    chapter: "4"
    rule: ann_tables
    builder: network_accuracy
    reported: ["4.4"]
    caption: "The performance of the MLP and the recurrent (LSTM) network per experiment, set and condition: accuracy (0-100%) and its standard deviation over the seeded runs."
    options: {precision: *accuracy_precision}
  - id: table_4_5
    chapter: "4"
    rule: ann_tables
    builder: model_comparison
    reported: ["4.5"]
    caption: "Comparing performance of DNF, MLP and RNN in the conditions of the individual and dyadic experiments, beside the nearest-block baseline; bold marks the highest model in each row, not statistical significance (0-100%)."
    options: {precision: *accuracy_precision}
  - id: table_4_9_correlations
    chapter: "4"
    rule: chapter4_tables
    builder: demographic_correlations
    reported: ["4.9"]
    label: "Section 4.9 correlations"
    caption: "Correlation of dyad accuracy (with the negotiation layer) with the dyad's demographic differences (Section 4.9)."
    options: {precision: {r: .4f, p: .3f}}  # Section 4.9 prints r = 0.0323
  - id: table_recovery
    chapter: "4"
    rule: recovery_exhibits
    builder: convergence
    label: "Parameter recovery: convergence"
    reported: "none"
    caption: "Recovery of the Distance policy from people who decide with a selective DNF of known parameters: per generating set, the training error of the generating and the fitted parameters (a fit above the generating set's own has not converged), and the test accuracy of both models beside the nearest-block baseline."
  - id: table_recovery_parameters
    chapter: "4"
    rule: recovery_exhibits
    builder: identifiability
    label: "Parameter recovery: identifiability"
    reported: "none"
    caption: "Which of the Distance policy's parameters the data pin down, read from the converged recovery fits only: mean recovery error, the depth of each parameter's error profile, and the verdict."
  - id: table_5_1
    chapter: "5"
    builder: normality_effect
    experiment: exp1
    measures: [robot_task_share, completion_time, conflicts]
    reported: "5.1"
    caption: "Jarque-Bera normal distribution test and Cohen d effect size for the objective measures (Experiment 1). H=0 means data has a normal distribution."
    # JB p and d at four decimals, as Tables 5.1-5.8 print them; H whole; the columns
    # the thesis does not print (statistic, chi-square p, signed d, d_z) at four too
    options: {precision: &jb_precision {jb_h: d, jb_p: .4f, cohen_d: .4f, jb_statistic: .4f, jb_p_chi2: .4f, d_signed: .4f, d_z: .4f}}
  - id: table_5_2
    chapter: "5"
    builder: descriptives
    experiment: exp1
    measures: [completion_time, robot_task_share, conflicts]
    reported: "5.2"
    caption: "Mean value and standard deviation of the objective measures (Experiment 1)."
    options:
      precision:  # Table 5.2: 440.2 (STD=64.18), 0.451 (STD=0.030 printed 0.03), 0.73 (STD=0.78)
        completion_time: {mean: .1f, sd: .2f}
        robot_task_share: &share_precision {mean: .3f, sd: .3f}
        conflicts: &conflicts_precision {mean: .2f, sd: .2f}
  - id: table_5_3
    chapter: "5"
    builder: normality_effect
    experiment: exp1
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "5.3"
    caption: "Jarque-Bera normal distribution test and Cohen d effect size for the subjective measures (Experiment 1). H=0 means data has a normal distribution."
    options: {precision: *jb_precision}
  - id: table_5_4
    chapter: "5"
    builder: descriptives
    experiment: exp1
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "5.4"
    caption: "Mean value and standard deviation of the subjective measures of the Godspeed questionnaire (Experiment 1)."
    options:
      # Table 5.4's body is not legible: three decimals are this project's choice
      precision: &godspeed_precision
        {anthropomorphism: &three {mean: .3f, sd: .3f}, animacy: *three, likeability: *three, perceived_intelligence: *three, perceived_safety: *three}
  - id: table_5_5
    chapter: "5"
    builder: attitudes
    dataset: interviews
    experiment: exp1
    reported: "5.5"
    caption: "Matrix coding of conditions vs attitudes (Experiment 1): how often participants described each condition with each attitude."
  - id: table_5_6
    chapter: "5"
    builder: normality_effect
    experiment: exp2
    measures: [robot_task_share, completion_time, conflicts]
    reported: "5.6"
    caption: "Jarque-Bera normal distribution test and Cohen d effect size for the objective measures (Experiment 2). H=0 means data has a normal distribution."
    options: {precision: *jb_precision}
  - id: table_5_7
    chapter: "5"
    builder: descriptives
    experiment: exp2
    measures: [completion_time, robot_task_share, conflicts]
    reported: "5.7"
    caption: "Mean value and standard deviation of the objective measures (Experiment 2)."
    options:
      precision:  # Table 5.7 prints 486.3 and 463.95: the time's mean at the finer of the two
        completion_time: {mean: .2f, sd: .2f}
        robot_task_share: *share_precision
        conflicts: *conflicts_precision
  - id: table_5_8
    chapter: "5"
    builder: normality_effect
    experiment: exp2
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "5.8"
    caption: "Jarque-Bera normal distribution test and Cohen d effect size for the subjective measures (Experiment 2). H=0 means data has a normal distribution."
    options: {precision: *jb_precision}
  - id: table_5_9
    chapter: "5"
    builder: descriptives
    experiment: exp2
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "5.9"
    caption: "Mean value and standard deviation of the subjective measures derived from the Godspeed questionnaire (Experiment 2)."
    options: {precision: *godspeed_precision}  # body not legible either
  - id: table_5_10
    chapter: "5"
    builder: bayes_rope
    config_section: bayes
    experiment: exp2
    measures: [robot_task_share, completion_time, conflicts]
    reported: "5.10"
    caption: "Bayesian comparison of the model and human decision-maker for objective measures."
    # Table 5.10 prints the tails at three significant digits and the negligible share at up to ten
    options: {precision: &bayes_5_precision {model_better: .3g, negligible: .10g, human_better: .3g, rope: g}}
  - id: table_5_11
    chapter: "5"
    builder: bayes_rope
    config_section: bayes
    experiment: exp2
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "5.11"
    caption: "Bayesian comparison of the model and human decision-maker for subjective measures."
    options: {precision: *bayes_5_precision}  # body not legible: as Table 5.10
  - id: table_bayes_estimation_exp2
    chapter: "5"
    label: "Bayesian estimation of the differences, Experiment 2"
    builder: bayes_estimation
    # the baycomp table's data conventions, not its test's (x, runs)
    config_section: [{bayes: [normalise, normalise_measures, divisor, rope, lower_is_better]}, bayes_estimation]
    seeded: true
    experiment: exp2
    conventions_of: "5.10"   # the per-table bayes settings it follows (same comparison)
    measures: [robot_task_share, completion_time, conflicts, anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "none"
    caption: "PyMC estimate of the model-minus-human difference per measure with its 95% HDI and the posterior shares below, inside and above the ROPE (beside Tables 5.10-5.11)."
    # this project's table: no thesis precision to follow
    options: {precision: {mean: .4f, hdi_low: .4f, hdi_high: .4f, model_better: .3g, negligible: .4g, other_better: .3g, rope: g, r_hat: .3f, ess_bulk: .0f}}
  - id: table_closed_loop_effects
    chapter: "5"
    rule: closed_loop_exhibits
    builder: effects
    label: "Closed-loop sessions: effects"
    reported: "none"
    caption: "Effects of the closed-loop sessions (the fitted architecture as the robot) per experiment and objective measure, beside the thesis's: means, the difference with its 95% CI, Cohen's d and d_z, paired t and the thesis's ANOVA, and the finding at alpha of each side (the thesis's from its Appendix A p) and whether they agree."
  - id: table_closed_loop_decisions
    chapter: "5"
    rule: closed_loop_exhibits
    builder: decisions
    label: "Closed-loop sessions: where the robot's time goes"
    reported: "none"
    caption: "Per experiment and condition: the share of steps the robot stands at the ready pose, how often the model names a block there, how often its field holds several peaks, and the blocks and conflicts per character."
  - id: table_closed_loop_power
    chapter: "5"
    rule: closed_loop_power
    builder: target_power
    label: "Power for target effects"
    reported: "none"
    caption: "Power of the Chapter 5 tests (the thesis's ANOVA and the paired t) to detect the thesis's differences, a smallest effect of interest and any effect the config gives, at each n, on the closed-loop sessions' spread and on the HRC input's: Monte Carlo, with statsmodels' analytic power in brackets."
  - id: table_rope_sensitivity
    chapter: "5"
    rule: rope_sensitivity
    builder: rope_table
    label: "ROPE sensitivity"
    reported: "none"
    caption: "How the Bayesian 'similar' verdict of model vs wizard depends on the ROPE: the probability of a negligible difference at the configured ROPE, and the ROPE from which similarity is automatic, on the closed-loop sessions' spread and on the HRC input's."
  - id: table_5_12
    chapter: "5"
    builder: conflict_counts
    experiment: exp2
    reported: "5.12"
    caption: "Number of conflicts per condition per occurrence (Experiment 2)."
  - id: table_5_13
    chapter: "5"
    builder: conflict_proportions
    experiment: exp2
    reported: "5.13"
    caption: "The z and p values of the Difference of Proportion test for the number of conflicts (Experiment 2)."
    options: {precision: {z: .4f, p: .3f, p_two_sided: .3f}}  # -0.2295, 0.591
  - id: table_5_14
    chapter: "5"
    builder: attitudes
    dataset: interviews
    experiment: exp2
    reported: "5.14"
    caption: "NVivo Matrix Coding Query for Conditions vs Attitudes (Experiment 2). Numbers show the number of times participants have described a condition with each attitude."
  - id: table_interviews_exp1
    chapter: "5"
    label: "Interview answers, Experiment 1"
    builder: interview_crosstab
    dataset: interviews
    experiment: exp1
    reported: ["text_5.8.1", "text_5.9"]
    caption: "Preferred condition by the condition found more like a human partner (Sections 5.8.1 and 5.9)."
  - id: table_interviews_exp2
    chapter: "5"
    label: "Interview answers, Experiment 2"
    builder: interview_crosstab
    dataset: interviews
    experiment: exp2
    reported: ["text_5.8.2", "text_5.9"]
    caption: "Preferred condition by the condition found more like a human partner (Sections 5.8.2 and 5.9)."
  - id: table_time_per_block_exp1
    chapter: "5"
    label: "Time per block, first and last character, Experiment 1"
    builder: time_per_block
    dataset: characters
    experiment: exp1
    reported: "text_5.9"
    caption: "Mean time per block for the first and the last character per condition, with the one-way ANOVA of the two (Section 5.9)."
    # Section 5.9 prints 11.435 (STD=2.94), 9.538 (STD=1.482), F = 7.16, p<0.0091
    options: {precision: {time_per_block: {mean: .3f, sd: .3f}, F: .2f, p: .2g}}
  - id: table_within_exp1
    chapter: "5"
    label: "Within-subject re-analysis, Experiment 1"
    builder: within_subject
    experiment: exp1
    measures: [completion_time, robot_task_share, conflicts, anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "none"
    caption: "The thesis's test (one-way ANOVA) beside the paired tests the within-subject design calls for (Experiment 1)."
    options:
      # smallest differences of interest, raw units (this project's choice): 30 s of
      # completion time, 2 points of robot share, half a conflict, half a Godspeed point
      equivalence_bounds: {completion_time: 30, robot_task_share: 0.02, conflicts: 0.5, anthropomorphism: 0.5, animacy: 0.5, likeability: 0.5, perceived_intelligence: 0.5, perceived_safety: 0.5}
      # this project's table: no thesis precision to follow
      precision: &within_precision {mean_difference: .4g, anova_f: .3f, anova_p: .4g, t: .3f, t_p: .4g, t_p_holm: .4g, wilcoxon_w: g, wilcoxon_p: .4g, rm_f: .3f, rm_p: .4g, tost_bound: g, tost_p: .4g}
  - id: table_within_exp2
    chapter: "5"
    label: "Within-subject re-analysis, Experiment 2"
    builder: within_subject
    experiment: exp2
    measures: [completion_time, robot_task_share, conflicts, anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    reported: "none"
    caption: "The thesis's test (one-way ANOVA) beside the paired tests the within-subject design calls for (Experiment 2)."
    options:
      # smallest differences of interest, raw units (this project's choice): 30 s of
      # completion time, 2 points of robot share, half a conflict, half a Godspeed point
      equivalence_bounds: {completion_time: 30, robot_task_share: 0.02, conflicts: 0.5, anthropomorphism: 0.5, animacy: 0.5, likeability: 0.5, perceived_intelligence: 0.5, perceived_safety: 0.5}
      precision: *within_precision
  - id: table_6_1
    chapter: "6"
    builder: car_orders
    dataset: car
    experiment: car
    reported: "none"
    caption: "Random order of trials for 16 participants. H is for the \"Wizard of Oz\" condition and M is for the Model condition."
  - id: table_6_2
    chapter: "6"
    builder: descriptives
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    reported: "none"
    caption: "Mean and standard deviation of the PeRDITA dimensions per condition (each participant's mean over its three trials)."
    options:
      # not printed in the thesis: Table 6.3's precision for the same dimensions
      precision: &perdita_precision
        {collaboration: &perdita {mean: .3f, sd: .2f}, interaction: *perdita, robot_perception: *perdita, acting: *perdita}
  - id: table_6_3
    chapter: "6"
    builder: car_by_position
    dataset: car
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    reported: "6.3"
    caption: "Mean and standard deviation of subjective measures based on the trial order."
    options: {precision: *perdita_precision}  # 321.563 (STD=102.55)
  - id: table_6_4
    chapter: "6"
    builder: descriptives
    experiment: car
    measures: [completion_time, robot_task_share, conflicts]
    reported: "6.4"
    caption: "Mean and standard deviation of the objective measure based on conditions."
    options:
      # Table 6.4 prints its cells at 3 to 8 significant digits (54.20833, 5.38, 0.038391704):
      # six significant digits keep every digit of most cells
      precision:
        {completion_time: &six {mean: .6g, sd: .6g}, robot_task_share: *six, conflicts: *six}
  - id: table_6_5
    chapter: "6"
    builder: car_order_anova
    dataset: car
    experiment: car
    measures: [completion_time]
    reported: "text_6.6"
    caption: "ANOVA Table for task completion time based on the order of trials (all six trial positions)."
    options: {precision: &anova_precision {SS: .6g, df: d, MS: .6g, F: .2f, p: .6g}}
  - id: table_6_6
    chapter: "6"
    builder: car_order_anova
    dataset: car
    experiment: car
    measures: [completion_time]
    reported: "6.6"
    caption: "ANOVA Table for task completion time of the Wizard of Oz condition based on the order of its trials."
    options: {condition: wizard, precision: *anova_precision}
  - id: table_6_7
    chapter: "6"
    builder: car_by_position
    dataset: car
    experiment: car
    measures: [completion_time, robot_task_share, conflicts]
    reported: "none"
    caption: "Mean and standard deviation of objective measures based on the trial order."
    options:
      # not printed in the thesis: Table 6.3's three and two decimals
      precision:
        {completion_time: *perdita, robot_task_share: *perdita, conflicts: *perdita}
  - id: table_6_8
    chapter: "6"
    builder: bayes_rope
    config_section: bayes
    experiment: car
    measures: [robot_task_share, completion_time, conflicts]
    reported: "6.8"
    caption: "Bayesian Comparison for the objective measures."
    # Table 6.8 prints the tails at seven significant digits (1.680241e-05) and the
    # negligible share at eight (0.99970587)
    options: {precision: &bayes_6_precision {model_better: .7g, negligible: .8g, human_better: .7g, rope: g}}
  - id: table_6_9
    chapter: "6"
    builder: bayes_rope
    config_section: bayes
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    reported: "none"
    caption: "Bayesian Comparison for the subjective measures."
    options: {precision: *bayes_6_precision}  # body not legible: as Table 6.8
  - id: table_within_car
    chapter: "6"
    label: "Within-subject re-analysis, car assembly"
    builder: within_subject
    experiment: car
    measures: [completion_time, robot_task_share, conflicts, collaboration, interaction, robot_perception, acting]
    reported: "none"
    caption: "The thesis's test (one-way ANOVA) beside the paired tests the within-subject design calls for (car assembly, per-participant means over three trials)."
    options:
      # smallest differences of interest, raw units (this project's choice): 5 s, 1 part
      # in 7 (0.14 of the share), half a conflict a trial, 10% of each PeRDITA maximum
      equivalence_bounds: {completion_time: 5, robot_task_share: 0.14, conflicts: 0.5, collaboration: 50, interaction: 50, robot_perception: 80, acting: 30}
      precision: *within_precision
  - id: table_mixed_car
    chapter: "6"
    label: "Mixed model with trial position, car assembly"
    builder: car_mixed_order
    dataset: car
    experiment: car
    measures: [completion_time, robot_task_share, conflicts, collaboration, interaction, robot_perception, acting]
    reported: "none"
    caption: "Each measure per trial: condition and trial position as fixed effects, a random intercept per participant (what the repeated, counterbalanced design calls for)."
    # this project's table: no thesis precision to follow
    options: {precision: {wizard_effect: .4g, p_condition: .3g, position_slope: .4g, p_position: .3g, participant_sd: .4g}}
  - id: table_A_1
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [completion_time]
    reported: "A.1"
    caption: "ANOVA Table for task completion time in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_2
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [robot_task_share]
    reported: "A.2"
    caption: "ANOVA Table for robot task share in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_3
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [conflicts]
    reported: "A.3"
    caption: "ANOVA Table for the number of conflicts in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_4
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [anthropomorphism]
    reported: "A.4"
    caption: "ANOVA Table for the Godspeed Anthropomorphism in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_5
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [animacy]
    reported: "A.5"
    caption: "ANOVA Table for the Godspeed Animacy in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_6
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [likeability]
    reported: "A.6"
    caption: "ANOVA Table for the Godspeed Likeability in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_7
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [perceived_intelligence]
    reported: "A.7"
    caption: "ANOVA Table for the Godspeed Perceived Intelligence in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_8
    chapter: "A"
    builder: anova
    experiment: exp1
    measures: [perceived_safety]
    reported: "A.8"
    caption: "ANOVA Table for the Godspeed Perceived Safety in the first experiment."
    options: {precision: *anova_precision}
  - id: table_A_9
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [completion_time]
    reported: "A.9"
    caption: "ANOVA Table for task completion time in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_10
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [robot_task_share]
    reported: "A.10"
    caption: "ANOVA Table for robot task share in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_11
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [conflicts]
    reported: "A.11"
    caption: "ANOVA Table for the number of conflicts in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_12
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [anthropomorphism]
    reported: "A.12"
    caption: "ANOVA Table for the Godspeed Anthropomorphism in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_13
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [animacy]
    reported: "A.13"
    caption: "ANOVA Table for the Godspeed Animacy in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_14
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [likeability]
    reported: "A.14"
    caption: "ANOVA Table for the Godspeed Likeability in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_15
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [perceived_intelligence]
    reported: "A.15"
    caption: "ANOVA Table for the Godspeed Perceived Intelligence in the second experiment."
    options: {precision: *anova_precision}
  - id: table_A_16
    chapter: "A"
    builder: anova
    experiment: exp2
    measures: [perceived_safety]
    reported: "A.16"
    caption: "ANOVA Table for the Godspeed Perceived Safety in the second experiment."
    options: {precision: *anova_precision}

figures:
  - id: fig_motion_distance
    chapter: "4"
    rule: motion_figure
    label: "Motion logs, distance condition"
    options: {condition: distance}
    caption: "Top view of one trial per experiment, distance condition: blocks at their start positions, wrist paths, picks numbered in grasp order."
  - id: fig_motion_colour
    chapter: "4"
    rule: motion_figure
    label: "Motion logs, colour condition"
    options: {condition: colour}
    caption: "Top view of one trial per experiment, colour condition: blocks at their start positions, wrist paths, picks numbered in grasp order."
  - id: fig_motion_colour_distance
    chapter: "4"
    rule: motion_figure
    label: "Motion logs, colour and distance condition"
    options: {condition: colour_distance}
    caption: "Top view of one trial per experiment, colour distance condition: blocks at their start positions, wrist paths, picks numbered in grasp order."
  - id: fig_motion_uninstructed
    chapter: "4"
    rule: motion_figure
    label: "Motion logs, uninstructed condition"
    options: {condition: uninstructed}
    caption: "Top view of one trial per experiment, uninstructed condition: blocks at their start positions, wrist paths, picks numbered in grasp order."
  - id: fig_3_4
    chapter: "4"
    rule: chapter4_figures
    builder: kernel_shapes
    data: none
    caption: "Examples of interaction kernels (Eq 4.2): working memory (green), detection (blue), selection (red); response to one active cell."
  - id: fig_4_3
    chapter: "4"
    rule: chapter4_figures
    builder: first_approach
    caption: "Distance model's activation over the table top; outlined in white: the predicted block (the one block above threshold); in gold: where the field is above threshold."
  - id: fig_4_4
    chapter: "4"
    rule: chapter4_figures
    builder: second_approach
    caption: "Distance model's activation over the table top; outlined in white: the predicted block (the one block above threshold); in gold: where the field is above threshold."
  - id: fig_4_5
    chapter: "4"
    rule: chapter4_figures
    builder: conflict_moment
    caption: "Own-field activation of participant 1 (left) and participant 2 (right) with the negotiation layer, at a moment both approach the same block; outlined in white: the block the layer predicts for each; in gold: where each field is above threshold."
  - id: fig_4_3_reference
    chapter: "4"
    rule: reference_figures
    builder: first_approach
    label: "Figure 4.3, reference fits"
    caption: "Figure 4.3 from the reference Distance fit the project ships (replicate 1): the model's activation over the table top; outlined in white: the predicted block (the one block above threshold); in gold: where the field is above threshold."
  - id: fig_4_4_reference
    chapter: "4"
    rule: reference_figures
    builder: second_approach
    label: "Figure 4.4, reference fits"
    caption: "Figure 4.4 from the reference Distance fit the project ships (replicate 1): the model's activation over the table top; outlined in white: the predicted block (the one block above threshold); in gold: where the field is above threshold."
  - id: fig_4_5_reference
    chapter: "4"
    rule: reference_figures
    builder: conflict_moment
    label: "Figure 4.5, reference fits"
    caption: "Figure 4.5 from the reference Distance layer the project ships (replicate 1): own-field activation of participant 1 (left) and participant 2 (right) at a moment both approach the same block; outlined in white: the block the layer predicts for each; in gold: where each field is above threshold."
  - id: fig_conflicts
    chapter: "4"
    rule: chapter4_tables
    builder: conflicts
    label: "Conflicts on the dyadic replays"
    caption: "Conflicts the models predict per trial on the test dyads, per dyadic condition (Section 4.5.4: the layer exists to prevent them): without the layer, the layer's fields with the coupling off, with the layer (mean over seeds, whiskers their range), beside the conflicts in the logs."
  - id: fig_conflicts_reference
    chapter: "4"
    rule: reference_tables
    builder: conflicts
    label: "Conflicts on the dyadic replays, reference fits"
    caption: "Conflicts the reference fits predict per trial on the test dyads, per dyadic condition: without the layer, the layer's fields with the coupling off, with the layer (mean over seeds, whiskers their range), beside the conflicts in the logs."
  - id: fig_recovery
    chapter: "4"
    rule: recovery_exhibits
    builder: recovered_parameters
    label: "Parameter recovery"
    caption: "Recovered against true parameters (each scaled to its search box), one point per generating set (hollow: a fit that did not converge), and each set's test accuracy: the generating model (the ceiling) beside the fitted one, with the nearest-block baseline."
  - id: anim_trial_distance
    chapter: "4"
    rule: chapter4_figures
    builder: trial_animation
    label: "Animation: one trial of the Distance model"
    formats: [gif]
    caption: "The Distance model's field over one test trial, one frame per sample."
  - id: fig_5_2
    chapter: "5"
    builder: godspeed_bars
    experiment: exp1
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    caption: "Bar graph for Godspeed questionnaire. Mean values of all categories for the first experiment. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_5_5
    chapter: "5"
    builder: godspeed_bars
    experiment: exp2
    measures: [anthropomorphism, animacy, likeability, perceived_intelligence, perceived_safety]
    caption: "Bar graph for the Godspeed questionnaire. Mean value of all categories for the second experiment. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_words_exp2
    chapter: "5"
    builder: word_counts
    dataset: reported
    experiment: exp2
    label: "Figures 5.6-5.7 as counts"
    options: {table: text_5.8.2_nvivo, prefix: words}
    caption: "The words Section 5.8.2 counts in the answers to the first interview question (its NVivo word maps, Figures 5.6-5.7, are pictures): bars drawn from the printed counts."
  - id: fig_words_positive_exp2
    chapter: "5"
    builder: word_counts
    dataset: reported
    experiment: exp2
    label: "Positive descriptions, Experiment 2"
    options: {table: text_5.8.2_nvivo, prefix: positive}
    caption: "Words used to describe the robot positively in each condition (Section 5.8.2): bars drawn from the printed counts."
  - id: fig_words_a18
    chapter: "A"
    builder: word_counts
    dataset: reported
    experiment: exp1
    measures: [negotiation]
    label: "Table A.18, legible part"
    options: {table: A.18}
    caption: "Table A.18's word counts (with negotiation layer, first experiment) as bars, drawn from the printed counts: only its continuation page is legible, whose words were each used once; Tables A.17, A.19 and A.20 give no legible counts."
  - id: fig_rope_sensitivity
    chapter: "5"
    rule: rope_sensitivity
    builder: rope_curves
    label: "ROPE sensitivity"
    caption: "P(difference is negligible) of model vs wizard as the ROPE widens, per objective measure, on the closed-loop sessions' spread (left) and the HRC input's (right); dots: the configured ROPE; dashed: 0.95."
  - id: fig_session
    chapter: "5"
    rule: closed_loop_exhibits
    builder: session_snapshot
    label: "Closed-loop session"
    caption: "One closed-loop session from above: the robot's own negotiation field and its simulation of the person, the blocks (the robot's target outlined), the person's hand and the robot's gripper."
  - id: anim_session
    chapter: "5"
    rule: closed_loop_exhibits
    builder: session_animation
    label: "Animation: a closed-loop session"
    formats: [gif]
    caption: "The robot's two negotiation fields over one character of a closed-loop session, one frame per step of the architecture."
  - id: fig_6_3
    chapter: "6"
    builder: condition_bars
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    caption: "Bar graph for Mean value of subjective measures from the PeRDITA questionnaire. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_4
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    caption: "Bar graph for Mean value of subjective measures from the PeRDITA questionnaire based on order of the trials. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_5
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    options: {condition: model}
    caption: "Bar graph of mean subjective measures for 3 trials using the model. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_6
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [collaboration, interaction, robot_perception, acting]
    options: {condition: wizard}
    caption: "Bar graph for Mean Subjective Measures for 3 trials with human decision-maker. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_7
    chapter: "6"
    builder: condition_bars
    experiment: car
    measures: [completion_time]
    caption: "Bar graph of mean task completion time based on conditions. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_8
    chapter: "6"
    builder: condition_bars
    experiment: car
    measures: [robot_task_share]
    caption: "Bar graph of mean robot task share based on conditions. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_9
    chapter: "6"
    builder: condition_bars
    experiment: car
    measures: [conflicts]
    caption: "Bar graph of mean the number of the conflicts based on conditions. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_10
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [completion_time]
    caption: "Bar graph of mean of task completion time (/second) based on the trial order. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_11
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [robot_task_share]
    caption: "Bar graph of mean of robot task share based on the trial order. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_6_12
    chapter: "6"
    builder: position_bars
    dataset: car
    experiment: car
    measures: [conflicts]
    caption: "Bar graph of mean of the number of the conflicts based on the trial order. Error bars are +-1 SEM (Standard Error of Mean)."
  - id: fig_A_1
    chapter: "A"
    builder: boxplots
    experiment: exp1
    measures: [completion_time, robot_task_share, conflicts]
    caption: "Boxplots for 3 objective measures: a. Task Completion Time, b. Robot Task Share and c. Number of Conflicts for the first HRC experiment."
  - id: fig_A_2
    chapter: "A"
    builder: boxplots
    experiment: exp1
    measures: [anthropomorphism, perceived_intelligence]
    caption: "Boxplots for 2 of subjective measures with significant difference between two conditions: a. Anthropomorphism, b. Perceived Intelligence in the first HRC experiment."
  - id: fig_A_3
    chapter: "A"
    builder: boxplots
    experiment: exp1
    measures: [animacy, likeability, perceived_safety]
    caption: "Boxplots for 3 of subjective measures: a. Animacy, b. Likeability and c. Perceived Safety in the first HRC experiment."
  - id: fig_A_4
    chapter: "A"
    builder: boxplots
    experiment: exp2
    measures: [completion_time, robot_task_share, conflicts]
    caption: "Boxplots for 3 objective measures: a. Task Completion Time, b. Robot Task Share and c. Number of Conflicts for the second HRC experiment."
  - id: fig_A_5
    chapter: "A"
    builder: boxplots
    experiment: exp2
    measures: [perceived_intelligence, perceived_safety]
    caption: "Boxplots for 2 other subjective measures: a. Perceived Intelligence, b. Perceived Safety in the second HRC experiment."
  - id: fig_A_6
    chapter: "A"
    builder: boxplots
    experiment: exp2
    measures: [anthropomorphism, animacy, likeability]
    caption: "Boxplots for 3 subjective measures: a. Anthropomorphism, b. Animacy and c. Likeability in the second HRC experiment."
