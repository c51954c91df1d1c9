profile: thorough
optimiser: IPOP-CMA-ES, 2000 evaluations
replicates: 3
commit: 5b875a358c9911fccaf0eefb20f891e09059cb14
config: config/config.yaml + config/reference_fits.yaml
command: snakemake --cores 2 --configfile config/reference_fits.yaml
minutes: 115.0
machine: '2-core AMD EPYC (AVX2, FMA), load 4-5: a test-config run and the default run beside it'
fit_inputs:
  dyadic: 4dac39a01afbd853fdffb0b3dd400296422cba59a20e2c46f069993743de0a91
  individual: 4ce2d61d64b0b308506deb74a087d334e80a9bb0a70a82a3d5c312eaee8bbd06
fit_input_sums:
  dyadic:
    rows: 59543
    t: 340413.22
    wrist_x: -533.5688956645394
    wrist_y: -56.57040789575433
    wrist_z: 1880.0885681752536
    next_block: 155279.0
  individual:
    rows: 46636
    t: 305402.54
    wrist_x: -1548.1309069162503
    wrist_y: -1682.4942780868842
    wrist_z: 1616.495036021268
    next_block: 142041.0
fits:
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
