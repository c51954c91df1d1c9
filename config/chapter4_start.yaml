# Starting parameters of the quick profile's fits (config chapter4.start), pinned
# from a thesis-profile run with the provenance below; a fit started from them
# replays their recorded training error (tests/pipeline/chapter4/test_start.py).
provenance:
  command: .venv/bin/snakemake --cores 2 --logger hrc-console --configfile config/thesis_profile.yaml
    -- results/chapter4/{distance,colour_distance,negotiation_distance,negotiation_colour,negotiation_colour_distance,negotiation_colour_distance_serial}/r1/fit.json
  commit: 067e90e88764988184a7993f62bd4764abab4275
  config: config/config.yaml + config/thesis_profile.yaml (seed 20240101)
fits:
  colour_distance:
    note: thesis-profile fit, replicate 1, 74 generations, test accuracy 75.84%
    train_error: 0.2129032258064516
    parameters:
      tau: 1.0039673504827145
      h: -1.6904070345904736
      c_e: 25.62621019529275
      s_e: 4.028857277700676
      c_i: 5.905144118843215
      s_i: 4.6623037078544876
      beta: 6.168149852121885
      c_gi: -0.0008386611669599642
      s_w: 9.554282128127905
  distance:
    note: thesis-profile fit, replicate 1, 202 generations, test accuracy 73.78%
    train_error: 0.26674803363167887
    parameters:
      tau: 2.668136974738968
      h: -1.6348879003264298
      c_e: 30.255181830601185
      s_e: 5.999990386906911
      c_i: 7.613066740438321
      s_i: 1.9118203260957438
      beta: 3.094890124056722
      c_gi: -0.08889066473929974
      s_w: 7.45756906650571
  negotiation_colour:
    note: thesis-profile fit, replicate 1, 68 generations, test accuracy 50.64%
    train_error: 0.4612903225806452
    parameters:
      tau: 19.969660732160484
      beta: 9.6173257753282
      c_e: 0.9748603458248128
      s_e: 5.569893950742306
      c_i: 20.537414560795337
      s_i: 10.090869863312454
      c_gi: -0.0191117543399294
  negotiation_colour_distance:
    note: thesis-profile fit, replicate 1, 61 generations, test accuracy 48.96%
    train_error: 0.49530761209593327
    parameters:
      tau: 17.433709542868893
      beta: 1.787882682663724
      c_e: 16.379167982147415
      s_e: 5.817673760845882
      c_i: 9.085216517941639
      s_i: 1.0484642176845076
      c_gi: -0.03319978324012307
  negotiation_colour_distance_serial:
    note: thesis-profile fit, replicate 1, 64 generations, test accuracy 48.92%
    train_error: 0.46332737030411447
    parameters:
      tau: 18.48705815013457
      beta: 4.8171813080073065
      c_e: 9.096544192202959
      s_e: 5.314980735537708
      c_i: 22.124120585038373
      s_i: 6.78774290221589
      c_gi: -0.01634328891149528
  negotiation_distance:
    note: thesis-profile fit, replicate 1, 87 generations, test accuracy 54.13%
    train_error: 0.4134199134199134
    parameters:
      tau: 19.407305801772143
      beta: 1.9710280619868803
      c_e: 6.910842870292524
      s_e: 5.2997142759793325
      c_i: 19.295307224406308
      s_i: 14.206216216537914
      c_gi: -0.0192127150398147
