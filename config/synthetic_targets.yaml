# Calibration targets of the synthetic HRC cohort (Experiments 1 and 2, Chapter 5).
# Per measure and condition: the per-participant mean and SD (ddof = 1) the cohort must
# reproduce, written as printed (strings keep the printed precision: the tolerance is half
# a unit of the last digit), and where the numbers come from. In the ledger these are
# by construction: agreement with them is no evidence about the thesis. `table` names the
# thesis table whose means and SDs of that measure the cohort reproduces by construction;
# `whole_tables` lists tables all of whose numbers follow by construction.
exp1:
  completion_time:  {source: "Table 5.2", table: "5.2", negotiation: ["440.2", "64.18"], no_negotiation: ["495.8", "57.78"]}
  robot_task_share: {source: "Table 5.2", table: "5.2", negotiation: ["0.451", "0.03"], no_negotiation: ["0.416", "0.021"]}
  conflicts:        {source: "Table 5.2", table: "5.2", negotiation: ["0.73", "0.78"], no_negotiation: ["5.85", "2.28"]}
  # Table 5.4 (Godspeed, Experiment 1) is empty in the extracted text. The condition
  # difference and the pooled SD come from Appendix A (for 40 + 40 participants
  # SS_Columns = 20 diff^2 and MS_Error = pooled variance); the negotiation mean is an
  # ASSUMPTION: equal to Experiment 2's negotiation mean (Table 5.9), the same model and task.
  anthropomorphism: {source: "A.4 (diff 0.500, SD 0.771); negotiation mean assumed from Table 5.9",
                     negotiation: ["2.88", "0.77"], no_negotiation: ["2.38", "0.77"]}
  animacy:          {source: "A.5 (diff 0.296, SD 0.773); negotiation mean assumed from Table 5.9",
                     negotiation: ["2.99", "0.77"], no_negotiation: ["2.69", "0.77"]}
  likeability:      {source: "A.6 (diff 0.290, SD 0.656); negotiation mean assumed from Table 5.9",
                     negotiation: ["3.62", "0.66"], no_negotiation: ["3.33", "0.66"]}
  # A.7 is not extracted: the difference follows from the text's F = 20.83 with an ASSUMED
  # pooled SD equal to Experiment 2's, sqrt((0.73^2 + 0.59^2) / 2) = 0.664.
  perceived_intelligence: {source: "text F = 20.83 (diff 0.677), SD assumed from Table 5.9",
                     negotiation: ["3.69", "0.66"], no_negotiation: ["3.01", "0.66"]}
  perceived_safety: {source: "A.8 (diff 0.175, SD 0.637); negotiation mean assumed from Table 5.9",
                     negotiation: ["3.68", "0.64"], no_negotiation: ["3.51", "0.64"]}
exp2:
  completion_time:  {source: "Table 5.7", table: "5.7", negotiation: ["486.3", "78.75"], wizard: ["463.95", "75.85"]}
  robot_task_share: {source: "Table 5.7", table: "5.7", negotiation: ["0.463", "0.038"], wizard: ["0.469", "0.032"]}
  # Table 5.13's z values pin the numbers of participants with 0, 1 and 2 conflicts
  # uniquely (n = 40 per condition); they are used exactly and Table 5.7's SDs follow.
  conflicts:        {source: "Table 5.13 z values", table: "5.7", whole_tables: ["5.12", "5.13"], negotiation: {0: 24, 1: 10, 2: 6}, wizard: {0: 25, 1: 12, 2: 3}}
  anthropomorphism: {source: "Table 5.9", table: "5.9", negotiation: ["2.875", "0.665"], wizard: ["3.025", "0.71"]}
  animacy:          {source: "Table 5.9", table: "5.9", negotiation: ["2.99", "0.73"], wizard: ["3.196", "0.71"]}
  likeability:      {source: "Table 5.9", table: "5.9", negotiation: ["3.615", "0.73"], wizard: ["3.68", "0.67"]}
  perceived_intelligence: {source: "Table 5.9", table: "5.9", negotiation: ["3.69", "0.73"], wizard: ["3.805", "0.59"]}
  perceived_safety: {source: "Table 5.9", table: "5.9", negotiation: ["3.683", "0.75"], wizard: ["3.73", "0.77"]}

# Post-experiment interviews (Sections 5.8.1-5.8.2). Q2 (preference) and Q3 (more like a
# human partner) counts are the text's. Section 5.8.1 accounts for 39 of 40 Q3 answers
# (33 + 1 + 4 + 1); the 40th is coded "unreported", not invented. Tables 5.5 and 5.14
# (attitudes to each condition in Q1) are not legible, so those shares are ASSUMPTIONS,
# following the text's description (mostly negative without the negotiation layer).
interviews:
  exp1:
    # Section 5.9 prints the two Q2 counts again ("32 out of 33", "5 out of 10"): the cohort
    # takes 5.8.1's, so those cells of Section 5.9 are by construction too (`also`).
    Q2: {source: "Section 5.8.1", table: "text_5.8.1", negotiation: 30, no_negotiation: 10,
         also: {"text_5.9": [[exp1_prefer_negotiation, all/count], [exp1_prefer_no_negotiation, all/count]]}}
    Q3: {source: "Section 5.8.1", table: "text_5.8.1", negotiation: 33, no_difference: 1, no_negotiation: 5, unreported: 1}
    Q1_assumed_attitudes:
      negotiation: {Positive: 0.55, Mixed: 0.3, Neutral: 0.1, Negative: 0.05}
      no_negotiation: {Positive: 0.1, Mixed: 0.25, Neutral: 0.1, Negative: 0.55}
  exp2:
    Q2: {source: "Section 5.8.2", table: "text_5.8.2", negotiation: 13, wizard: 20, no_preference: 7}
    Q3: {source: "Section 5.8.2", table: "text_5.8.2", negotiation: 17, wizard: 17, no_difference: 6}
    # Section 5.9 crosses Q2 with Q3 (16 of the 20 who preferred the wizard found it more
    # human-like, 11 of the 13 for the model, 2 and 1 of the 7 without a preference); with
    # the counts above that pins every cell (Q2 -> Q3 answers), so the cohort takes it exactly.
    Q2_by_Q3:
      source: "Section 5.9 with Section 5.8.2's counts"
      table: "text_5.9"
      rows: [exp2_prefer_wizard, exp2_prefer_negotiation, exp2_no_preference, exp2_preferred_the_more_human_like]
      wizard: {wizard: 16, negotiation: 4, no_difference: 0}
      negotiation: {negotiation: 11, wizard: 0, no_difference: 2}
      no_preference: {negotiation: 2, wizard: 1, no_difference: 4}
    Q1_assumed_attitudes:
      negotiation: {Positive: 0.4, Mixed: 0.35, Neutral: 0.15, Negative: 0.1}
      wizard: {Positive: 0.45, Mixed: 0.3, Neutral: 0.15, Negative: 0.1}

# Car assembly (Chapter 6): 16 participants in Table 6.1's orders, 3 trials per condition.
# Objective measures: per-participant means over the three trials (Table 6.4). Table 6.4's
# model robot share prints 0.44047, but no whole number of parts rounds to it (148 parts of
# 336 = 0.440476, printed truncated): the target is that share, rounded.
car:
  orders: data/reported/table_6_1_orders.csv
  completion_time:  {source: "Table 6.4", table: "6.4", model: ["54.20833", "5.38"], wizard: ["53.0833", "5.90856"]}
  robot_task_share: {source: "Table 6.4 (model mean read as 0.44048)", table: "6.4", model: ["0.44048", "0.0275"], wizard: ["0.4583", "0.038391704"]}
  conflicts:        {source: "Table 6.4", table: "6.4", model: ["0.145833", "0.171"], wizard: ["0.08333", "0.1491"]}
  # ASSUMPTIONS sized from Table 6.6: seconds saved per trial position (learning; the
  # Wizard's three positions spread with SS = 411.17 over 3 x 16 trials, about 3.6 s per
  # Wizard trial, two positions apart), and the SD of a trial around its participant's
  # condition mean (MS_error 50.9 less Table 6.4's between-participant variance, about 30).
  learning_s_per_trial: 1.8
  trial_noise_s: 4.0
  perdita:
    source: "Table 6.3 (dimension sums per trial position, both conditions)"
    table: "6.3"
    whole_tables: ["6.3"]              # its 48 means and SDs, every number of the table
    t1: {collaboration: ["321.563", "102.55"], interaction: ["331.875", "104.19"], robot_perception: ["438.75", "135.136"], acting: ["206.875", "42.49"]}
    t2: {collaboration: ["340.625", "101.57"], interaction: ["349.0625", "99.34"], robot_perception: ["443.4375", "148.8"], acting: ["200.938", "65.98"]}
    t3: {collaboration: ["315", "116.56"], interaction: ["340.938", "104.47"], robot_perception: ["440", "174.83"], acting: ["199.063", "59.11"]}
    t4: {collaboration: ["352.5", "90.4986"], interaction: ["359.375", "90.864"], robot_perception: ["479.375", "169.14"], acting: ["205.313", "55.30"]}
    t5: {collaboration: ["360.625", "90.637"], interaction: ["367.1875", "95.76"], robot_perception: ["478.438", "161.83"], acting: ["217.813", "53.35"]}
    t6: {collaboration: ["365.3125", "90.98"], interaction: ["361.875", "97.96"], robot_perception: ["502.813", "154.22"], acting: ["215", "53.45"]}
