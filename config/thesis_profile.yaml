# The thesis GA budget for the Chapter 4 fits (Section 4.6), for the parameter recovery
# and for the MLP and LSTM runs (Section 4.10), over config/config.yaml; the GA starts from
# the search box (no pinned start, as the thesis fitted), two threads per fit:
#   snakemake --cores 2 --logger hrc-console --configfile config/thesis_profile.yaml
chapter4:
  profile: thesis
  start: null
  threads: 2
  recovery:
    profile: thesis
ann:
  profile: thesis
