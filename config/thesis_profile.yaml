# The thesis GA budget for the Chapter 4 fits (Section 4.6), over config/config.yaml:
#   snakemake --cores 2 --configfile config/thesis_profile.yaml
chapter4:
  profile: thesis
