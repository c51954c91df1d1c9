# The thesis GA budget for the Chapter 4 fits (Section 4.6), over config/config.yaml, from
# the search box (no pinned start, as the thesis fitted):
#   snakemake --cores 2 --configfile config/thesis_profile.yaml
chapter4:
  profile: thesis
  start: null
  threads: 2
