# The reference fits shipped in data/chapter4/reference_fits/ (Tables 4.1-4.3 "reference
# fits" of the default run are built from them), over config/config.yaml: the default
# cohort fitted with the 'thorough' budget in three seeded replicates. Remake them with
#   snakemake --cores 2 --configfile config/reference_fits.yaml -- <the fit.json targets>
# then `hrc-pipeline ship-fits` (see data/chapter4/reference_fits/README.md).
chapter4:
  profile: thorough
  replicates: 3
