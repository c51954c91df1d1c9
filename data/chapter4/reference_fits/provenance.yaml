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
# Added later, from the default cohort regenerated on a 2-core AMD EPYC (AVX2), whose
# fitting inputs' bytes differ from the AVX-512 machine's (the SHA-256 above do not match);
# on it every shipped fit replays its recorded training error (to 1e-12) and every policy
# fit its train and test accuracy exactly (tests/pipeline/chapter4/test_reference_fits.py).
fit_input_sums:
  dyadic:
    rows: 59487
    t: 335895.05
    wrist_x: -804.8695160059355
    wrist_y: -83.58641820723
    wrist_z: 1878.0488841229885
    next_block: 155700.0
  individual:
    rows: 46463
    t: 302933.51
    wrist_x: -1557.635852728414
    wrist_y: -1651.5676158810024
    wrist_z: 1607.6509743980635
    next_block: 140904.0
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
