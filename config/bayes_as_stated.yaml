# The Bayesian comparisons as the thesis's text states them, over config/config.yaml:
# every measure "normalised based on the maximum values" (Sections 5.8.2 and 6.6), and
# "Model is better" read as better, the lower tail where lower is better. The thesis's own
# numbers do not follow this reading (docs/statistics.md, "Bayesian conventions"), so it is not the default.
#   snakemake --cores 2 --configfile config/bayes_as_stated.yaml
bayes:
  normalise_measures: {conflicts: max}   # overlays merge key by key: name it to undo it
  lower_is_better: [completion_time, conflicts]
  tables:
    "5.10": {normalise_measures: {completion_time: max, robot_task_share: max, conflicts: max}}
