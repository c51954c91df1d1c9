# The HRC tables of Experiments 1-2 and the car task from the closed-loop sessions (the
# fitted architecture as the robot), over config/config.yaml:
#   snakemake --cores 2 --logger hrc-console --configfile config/closed_loop.yaml
input:
  hrc: closed_loop
