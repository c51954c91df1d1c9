"""Reproduction pipeline of 'A Novel Decision-Making Architecture for Human-Robot
Collaboration': data -> measures and model fits -> every thesis exhibit -> the ledger.

    make reproduce                                       # everything, readable console
    snakemake --cores 2                                  # everything
    snakemake --cores 2 reports/tables/table_A_1.md      # one table
"""

import sys

from pipeline import config as pipeline_config
from pipeline.errors import InputError


configfile: "config/config.yaml"


try:
    for path in workflow.configfiles:  # what Snakemake's own reading lets pass: repeated keys
        pipeline_config.read_yaml(path)
    pipeline_config.validate(config, " + ".join(map(str, workflow.configfiles)) or "config")
except InputError as err:
    sys.exit(f"error: {err}")


# Rules carry a `group` (inputs, hrc_inputs, exhibits) that only a cluster run uses
# (a local run ignores groups): with the Slurm profiles' group-components each group's short
# jobs go to the cluster as one job instead of dozens of a few seconds each.
include: "pipeline/rules/common.smk"
include: "pipeline/rules/inputs.smk"
include: "pipeline/rules/hrc.smk"
include: "pipeline/rules/motion.smk"
include: "pipeline/rules/chapter4.smk"
include: "pipeline/rules/ann.smk"
include: "pipeline/rules/closed_loop.smk"
include: "pipeline/rules/tables.smk"


rule all:
    default_target: True
    input:
        EXHIBIT_OUTPUTS,
        FITS,
        "reports/ledger.md",
        "reports/report.html",
        "reports/manifest.sha256",
