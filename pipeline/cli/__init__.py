"""Command line of the pipeline; the Snakemake rules call these steps one by one.

Each module of this package holds the steps of one rule group and does only this: parse
the arguments, read the inputs, call one function of the wings below, write the outputs.
Values from the config reach a step as arguments (the rule passes them), never by the
step opening the config file.

    hrc-pipeline --help
    hrc-pipeline table --help
"""
