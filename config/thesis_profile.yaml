# The thesis GA budget for the Chapter 4 fits (Section 4.6) and for the parameter
# recovery, over config/config.yaml, from the search box (no pinned start, as the thesis
# fitted), two threads per fit:
#   snakemake --cores 2 --logger hrc-console --configfile config/thesis_profile.yaml
chapter4:
  profile: thesis
  start: null
  threads: 2
  recovery:
    profile: {population: 200, max_generations: 1000}
