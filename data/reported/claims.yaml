# The thesis's headline claims (abstract, each chapter's results and discussion), each with
# what bears on it. Read by `python -m pipeline ledger --claims` (pipeline/reproduction/claims.py),
# which gives every claim a verdict by a fixed rule; the ledger and the report open with them.
#
# Fields of a claim:
#   id       short, unique; section: where the thesis says it; words: its words (quoted or
#            closely paraphrased, "..." marks a cut).
#   checks   what the claim asserts about numbers the thesis prints, one comparison each:
#            "CELL OP CELL" or "CELL OP NUMBER", CELL = table|row|column as in
#            thesis_numbers.csv, OP one of < <= > >= ==. A check is judged over the printed
#            numbers' rounding intervals (and bounds: "p<0.0091" is any p below it): true,
#            false, or unsettled when the interval straddles the comparison.
#   evidence ledger cells (table|row|column, * and ? as wildcards) whose derived checks test
#            the numbers the claim rests on, and whose data rows would test it on real data.
#   simulation  (optional) the closed-loop prediction of the same effect: experiment (exp1,
#            exp2, car), measure, and the thesis's finding for first minus other condition:
#            lower, higher or no difference; or a list of them, all to be reached.
#   note     (optional) what a reader should know beside the verdict.
claims:
  - id: distance-accuracy
    section: "4.8, Table 4.1; abstract"
    words: "The Distance policy model predicts the block picked next with 84.69 % accuracy on the test set (89.52 % training); decision policies 'can be modelled ... with acceptable accuracy for individual performances'."
    evidence: ["4.1|model/test|distance", "4.1|model/test|distance/sd"]
  - id: integrator-accuracy
    section: "4.8, Table 4.1"
    words: "The policy integrator (Colour and Distance) predicts the next block with 86.26 % accuracy on the test set."
    evidence: ["4.1|model/test|colour_distance", "4.1|model/test|colour_distance/sd"]
  - id: uninstructed-accuracy
    section: "4.11; conclusions"
    words: "When participants performed the task without any instruction ... using the system only with Distance policy models resulted in 87.78 % prediction accuracy."
    evidence: ["text_4.11|uninstructed/all|distance"]
  - id: layer-gain-colour
    section: "4.8, Table 4.3"
    words: "The negotiation layer raises the prediction accuracy in the dyadic experiment, by 26 % in the Colour condition."
    evidence: ["text_4.11|gain/colour|points", "4.3|*|*"]
  - id: dnf-beats-ann-individual
    section: "4.10-4.11, Tables 4.1 and 4.4"
    words: "For the test data, DNF outperformed both RNN and MLP (individual experiment)."
    checks:
      - "4.1|model/test|distance > 4.4|mlp/individual/test|distance"
      - "4.1|model/test|distance > 4.4|lstm/individual/test|distance"
      - "4.1|model/test|colour_distance > 4.4|mlp/individual/test|colour_distance"
      - "4.1|model/test|colour_distance > 4.4|lstm/individual/test|colour_distance"
    evidence: ["4.4|*/individual/test|*"]
  - id: ann-close-on-training
    section: "4.11"
    words: "Despite the close performance of the RNN models to DNF models for the training data in some conditions, for the test data, DNF outperformed both RNN and MLP."
    checks:
      - "4.4|lstm/individual/train|colour_distance < 4.1|model/train|colour_distance"
      - "4.4|lstm/individual/test|colour_distance < 4.1|model/test|colour_distance"
    evidence: ["4.4|*/individual/*|*"]
    note: "The MLP's printed training accuracy for Colour and Distance (92.23 %) is above the DNF's (86.7 %): on training data a network is not merely close but better there."
  - id: exp1-time
    section: "5.8.1, Table 5.2, Table A.1"
    words: "With the negotiation layer the task completion time is significantly lower (440.2 vs 495.8 s)."
    checks:
      - "5.2|completion_time|negotiation/mean < 5.2|completion_time|no_negotiation/mean"
      - "A.1|Columns|p < 0.05"
    evidence: ["A.1|Columns|F", "A.1|Columns|p", "text_5.8.1|completion_time|*"]
    simulation: {experiment: exp1, measure: completion_time, thesis: lower}
  - id: exp1-task-share
    section: "5.8.1, Table 5.2, Table A.2"
    words: "With the negotiation layer the robot's task share is significantly higher (0.451 vs 0.416)."
    checks:
      - "5.2|robot_task_share|negotiation/mean > 5.2|robot_task_share|no_negotiation/mean"
      - "A.2|Columns|p < 0.05"
    evidence: ["A.2|Columns|F", "A.2|Columns|p", "text_5.8.1|robot_task_share|*"]
    simulation: {experiment: exp1, measure: robot_task_share, thesis: higher}
  - id: exp1-conflicts
    section: "5.8.1, Table 5.2, Table A.3"
    words: "With the negotiation layer there are significantly fewer conflicts (0.73 vs 5.85 per session)."
    checks:
      - "5.2|conflicts|negotiation/mean < 5.2|conflicts|no_negotiation/mean"
      - "A.3|Columns|p < 0.05"
    evidence: ["A.3|Columns|F", "A.3|Columns|p", "text_5.8.1|conflicts|*"]
    simulation: {experiment: exp1, measure: conflicts, thesis: lower}
  - id: exp1-all-measures
    section: "5.9"
    words: "All subjective and objective measures were significantly improved in the first HRC experiment after introducing the negotiation layer."
    checks:
      - "A.1|Columns|p < 0.05"
      - "A.2|Columns|p < 0.05"
      - "A.3|Columns|p < 0.05"
      - "A.4|Columns|p < 0.05"
      - "A.5|Columns|p < 0.05"
      - "A.6|Columns|p < 0.05"
      - "text_5.8.1|perceived_intelligence|p < 0.05"
      - "A.8|Columns|p < 0.05"
    evidence: ["A.?|Columns|p"]
    note: "Appendix A prints p = 0.0911 (animacy), 0.0516 (likeability) and 0.2232 (perceived safety), and Section 5.9 itself says only two Godspeed categories differ significantly."
  - id: exp1-godspeed-two
    section: "5.9, Tables A.4-A.8"
    words: "The score was significantly higher for two categories, namely Anthropomorphism and Perceived Intelligence."
    checks:
      - "A.4|Columns|p < 0.05"
      - "text_5.8.1|perceived_intelligence|p < 0.05"
      - "A.5|Columns|p >= 0.05"
      - "A.6|Columns|p >= 0.05"
      - "A.8|Columns|p >= 0.05"
    evidence: ["A.4|Columns|*", "A.5|Columns|*", "A.6|Columns|*", "A.8|Columns|*", "text_5.8.1|anthropomorphism|*", "text_5.8.1|perceived_intelligence|*"]
  - id: exp1-godspeed-all-better
    section: "5.9, Table 5.4"
    words: "The result of the Godspeed questionnaire showed that the robot with the negotiation layer scored better in all categories."
    evidence: ["5.4|*|*"]
    note: "Table 5.4's means were not legible in the text this project reads, so nothing printed tests it."
  - id: exp1-prefer-human-like
    section: "5.9"
    words: "32 out of 33 participants who preferred the robot with the negotiation layer also considered it more human-like."
    checks:
      - "text_5.9|exp1_prefer_negotiation|human_like_negotiation/count <= text_5.9|exp1_prefer_negotiation|all/count"
    evidence: ["text_5.9|exp1_prefer_negotiation|*", "text_5.8.1|Q2|*"]
    note: "Section 5.8.1 counts 30 participants preferring the layer (Q2), not 33; 33 is its count of who found the layer more human-like (Q3)."
  - id: exp1-prefer-faster
    section: "5.9"
    words: "Only 5 out of 10 participants who preferred the robot without the negotiation layer also considered it more human-like."
    checks:
      - "text_5.9|exp1_prefer_no_negotiation|human_like_no_negotiation/count <= text_5.9|exp1_prefer_no_negotiation|all/count"
    evidence: ["text_5.9|exp1_prefer_no_negotiation|*", "text_5.8.1|Q2|*"]
  - id: exp1-q3-counts
    section: "5.8.1"
    words: "Asked which condition was more human-like, 33 chose the robot with the negotiation layer, 1 saw no difference, 4 the robot without it as faster and 1 as unpredictable."
    checks:
      - "text_5.8.1|Q3|negotiation/count > text_5.8.1|Q3|no_negotiation_faster/count"
    evidence: ["text_5.8.1|Q3|*"]
  - id: exp1-adaptation-conflicts
    section: "5.9"
    words: "The 12 participants who changed from parallel to turn-taking experienced a high number of conflicts in the first trial (6.25, STD 1.14), higher than the overall mean of 5.85 (STD 2.28)."
    checks:
      - "text_5.9|conflicts_first_trial_no_negotiation|mean > 5.2|conflicts|no_negotiation/mean"
    evidence: ["text_5.9|conflicts_first_trial_no_negotiation|*"]
  - id: exp1-time-per-block-no-layer
    section: "5.9"
    words: "Without the negotiation layer the time per block goes from 11.435 s to 10.254 s; a one-way ANOVA shows a significant reduction (F = 7.16, p < 0.0091)."
    checks:
      - "text_5.9|time_per_block_no_negotiation/last|mean < text_5.9|time_per_block_no_negotiation/first|mean"
      - "text_5.9|time_per_block_no_negotiation|p < 0.05"
    evidence: ["text_5.9|time_per_block_no_negotiation|*", "text_5.9|time_per_block_no_negotiation/*|*"]
  - id: exp1-time-per-block-layer
    section: "5.9"
    words: "With the negotiation layer the time per block goes from 9.538 s to 9.16 s; a one-way ANOVA shows no significant difference (F = 1.37, p < 0.2446)."
    checks:
      - "text_5.9|time_per_block_negotiation|F < 3.96"
    evidence: ["text_5.9|time_per_block_negotiation|*", "text_5.9|time_per_block_negotiation/*|*"]
    note: "3.96 is the 5 % critical value of F(1, 78), the degrees of freedom of 40 + 40 participants; the printed bound p < 0.2446 alone cannot say p > 0.05."
  - id: exp2-no-difference
    section: "abstract; 5.8.2, Tables A.9-A.16"
    words: "No significant difference was found for any of the measures between the human decision-maker and the complete model."
    checks:
      - "A.9|Columns|p >= 0.05"
      - "A.10|Columns|p >= 0.05"
      - "A.12|Columns|p >= 0.05"
      - "A.13|Columns|p >= 0.05"
      - "A.14|Columns|p >= 0.05"
      - "A.15|Columns|p >= 0.05"
      - "A.16|Columns|p >= 0.05"
    evidence: ["A.9|Columns|*", "A.1?|Columns|*"]
    note: "Table A.11 (conflicts) was not legible; its test is the simulation's and the real data's."
  - id: exp2-time
    section: "5.9, Table 5.7, Table A.9"
    words: "In the second HRC experiment the robot with the human decision-maker has a slightly lower task completion time; this difference was not significant."
    checks:
      - "5.7|completion_time|wizard/mean < 5.7|completion_time|negotiation/mean"
      - "A.9|Columns|p >= 0.05"
    evidence: ["A.9|Columns|F", "A.9|Columns|p"]
    simulation: {experiment: exp2, measure: completion_time, thesis: no difference}
  - id: exp2-task-share
    section: "5.8.2, Table 5.7, Table A.10"
    words: "The robot's task share does not differ significantly between the model and the human decision-maker (0.463 vs 0.469)."
    checks:
      - "A.10|Columns|p >= 0.05"
    evidence: ["A.10|Columns|F", "A.10|Columns|p"]
    simulation: {experiment: exp2, measure: robot_task_share, thesis: no difference}
  - id: exp2-conflicts
    section: "5.8.2, Tables 5.7, 5.12-5.13"
    words: "Conflicts do not differ significantly between the model and the human decision-maker (0.55 vs 0.45); the proportions of sessions with 0, 1 and 2 conflicts do not differ (z tests)."
    checks:
      - "5.13|no_conflicts|p >= 0.05"
      - "5.13|one_conflict|p >= 0.05"
      - "5.13|two_conflicts|p >= 0.05"
    evidence: ["5.7|conflicts|*", "5.13|*|p"]
    simulation: {experiment: exp2, measure: conflicts, thesis: no difference}
  - id: exp2-wizard-slightly-better
    section: "abstract; 5.8.2, Tables 5.7 and 5.9"
    words: "The robot with a human decision-maker scored slightly better in all measures."
    checks:
      - "5.7|completion_time|wizard/mean < 5.7|completion_time|negotiation/mean"
      - "5.7|robot_task_share|wizard/mean > 5.7|robot_task_share|negotiation/mean"
      - "5.7|conflicts|wizard/mean < 5.7|conflicts|negotiation/mean"
      - "5.9|anthropomorphism|wizard/mean > 5.9|anthropomorphism|negotiation/mean"
      - "5.9|animacy|wizard/mean > 5.9|animacy|negotiation/mean"
      - "5.9|likeability|wizard/mean > 5.9|likeability|negotiation/mean"
      - "5.9|perceived_intelligence|wizard/mean > 5.9|perceived_intelligence|negotiation/mean"
      - "5.9|perceived_safety|wizard/mean > 5.9|perceived_safety|negotiation/mean"
    evidence: ["5.7|*|*", "5.9|*|*"]
  - id: exp2-bayes-similar
    section: "abstract; 5.8.2, Table 5.10"
    words: "A further Bayesian comparison of the data suggests a high probability of similarity between the model and the human decision-maker."
    checks:
      - "5.10|completion_time|negligible > 0.95"
      - "5.10|robot_task_share|negligible > 0.95"
      - "5.10|conflicts|negligible > 0.95"
    evidence: ["5.10|*|negligible", "5.10|*|model_better", "5.10|*|human_better"]
  - id: exp2-human-like-17
    section: "abstract; 5.8.2"
    words: "When asked which condition is more human-like, 17 participants identified the robot using the complete model and an equal number the robot controlled by a human decision-maker."
    checks:
      - "text_5.8.2|Q3|negotiation/count == text_5.8.2|Q3|wizard/count"
      - "text_5.8.2|Q3|negotiation/count == 17"
    evidence: ["text_5.8.2|Q3|*"]
  - id: exp2-no-difference-6
    section: "abstract; 5.8.2"
    words: "6 participants found no difference between the robot being controlled by a human decision-maker and being controlled using the complete model."
    checks:
      - "text_5.8.2|Q3|no_difference/count == 6"
    evidence: ["text_5.8.2|Q3|*"]
  - id: exp2-preferred-human-like
    section: "5.9"
    words: "A total of 25 participants preferred the condition they found more human-like (16 of the 20 who preferred the wizard, 11 of the 13 who preferred the model)."
    checks:
      - "text_5.9|exp2_prefer_wizard|human_like_wizard/count <= text_5.9|exp2_prefer_wizard|all/count"
      - "text_5.9|exp2_prefer_negotiation|human_like_negotiation/count <= text_5.9|exp2_prefer_negotiation|all/count"
      - "text_5.9|exp2_preferred_the_more_human_like|all/count == 25"
    evidence: ["text_5.9|exp2_preferred_the_more_human_like|*", "text_5.9|exp2_prefer_*|*"]
    note: "16 + 11 is 27, not 25."
  - id: car-no-difference
    section: "6.6-6.7, Table 6.4"
    words: "In the car task the human decision-maker scored slightly better than the model in all the objective measures but no significant difference was found."
    checks:
      - "6.4|completion_time|wizard/mean < 6.4|completion_time|model/mean"
      - "6.4|robot_task_share|wizard/mean > 6.4|robot_task_share|model/mean"
      - "6.4|conflicts|wizard/mean < 6.4|conflicts|model/mean"
      - "text_6.6|model_vs_wizard/completion_time|p >= 0.05"
      - "text_6.6|model_vs_wizard/robot_task_share|p >= 0.05"
      - "text_6.6|model_vs_wizard/conflicts|p >= 0.05"
    evidence: ["text_6.6|model_vs_wizard/*|p", "6.4|*|*"]
    simulation:
      - {experiment: car, measure: completion_time, thesis: no difference}
      - {experiment: car, measure: robot_task_share, thesis: no difference}
      - {experiment: car, measure: conflicts, thesis: no difference}
  - id: car-bayes-similar
    section: "6.7, Table 6.8"
    words: "A further Bayesian comparison of the data revealed a high probability of similarity between these two conditions."
    checks:
      - "6.8|completion_time|negligible > 0.95"
      - "6.8|robot_task_share|negligible > 0.95"
      - "6.8|conflicts|negligible > 0.95"
    evidence: ["6.8|*|negligible", "6.8|*|model_better", "6.8|*|human_better"]
  - id: car-order-effect
    section: "6.6-6.7, Table 6.6"
    words: "A significant difference was found in the task completion time between the first and the last trial, also when only looking at the human decision-maker trials."
    checks:
      - "text_6.6|order_all|p < 0.05"
      - "text_6.6|order_wizard|p < 0.05"
    evidence: ["text_6.6|order_all|*", "text_6.6|order_wizard|*", "6.6|*|*"]
  - id: car-subjective-order
    section: "6.6"
    words: "An overall improvement in scores can be observed over the trials, however, no significant difference (collaboration, interaction, robot perception, acting)."
    checks:
      - "text_6.6|order/collaboration|p >= 0.05"
      - "text_6.6|order/interaction|p >= 0.05"
      - "text_6.6|order/robot_perception|p >= 0.05"
      - "text_6.6|order/acting|p >= 0.05"
    evidence: ["text_6.6|order/*|p", "6.3|*|*"]
  - id: car-fewer-conflicts
    section: "6.7"
    words: "Fewer conflicts were recorded in the car assembling experiment when compared to the previous HRC experiments."
    checks:
      - "6.4|conflicts|model/mean < 5.7|conflicts|negotiation/mean"
      - "6.4|conflicts|wizard/mean < 5.7|conflicts|wizard/mean"
    evidence: ["6.4|conflicts|*", "5.7|conflicts|*"]
    note: "Table 6.4's conflicts are per trial (a mean of three trials), Table 5.7's per session."
