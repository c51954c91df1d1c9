profile: thorough
optimiser: IPOP-CMA-ES, 2000 evaluations per fit, from the box's centre (policies) or the individual models
  (layers)
replicates: 3
commit: d214e3430285a280465f6ea03c46a612ba29fe67
config: config/config.yaml + config/reference_fits.yaml
command: snakemake --cores 2 --configfile config/reference_fits.yaml -- results/chapter4/<fit>/r<1-3>/fit.json
  results/chapter4/colour/fit.json
minutes: 55.3
machine: 2-core Intel Xeon (AVX-512), beside other work (load about 2-3)
fit_inputs:
  dyadic: 8c5082f51d5359c1ede8be304f19c933d1072036f0c8054ee560395178e82ecf
  individual: 7adb6a5ea0fc32f171a2d43c0f39c267fbd97fb389161b2a9a8d17feda08c09a
fits:
- colour/r1/fit.json
- colour_distance/r1/fit.json
- colour_distance/r2/fit.json
- colour_distance/r3/fit.json
- distance/r1/fit.json
- distance/r2/fit.json
- distance/r3/fit.json
- negotiation_colour/r1/fit.json
- negotiation_colour/r2/fit.json
- negotiation_colour/r3/fit.json
- negotiation_colour_distance/r1/fit.json
- negotiation_colour_distance/r2/fit.json
- negotiation_colour_distance/r3/fit.json
- negotiation_colour_distance_serial/r1/fit.json
- negotiation_colour_distance_serial/r2/fit.json
- negotiation_colour_distance_serial/r3/fit.json
- negotiation_distance/r1/fit.json
- negotiation_distance/r2/fit.json
- negotiation_distance/r3/fit.json
