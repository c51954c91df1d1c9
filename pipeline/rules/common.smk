# Shared names for the rules: where the inputs are and how outputs say where they came from.
import sys
from pathlib import Path

import yaml

from pipeline import registry

PYTHON = sys.executable
ENV = "../envs/pipeline.yaml"
SEED = config["seed"]
SYNTHETIC_HRC = config["input"]["hrc"] == "synthetic"

if SYNTHETIC_HRC:
    HRC_CHARACTERS = "data/raw/synthetic/hrc_characters.csv"
    HRC_QUESTIONNAIRE = "data/raw/synthetic/questionnaire_items.csv"
    TARGETS = config["synthetic"]["hrc"]["targets"]
    DATA_LABEL = f"synthetic cohort, seed {SEED}"
    CAR_ORDERS = [yaml.safe_load(Path(TARGETS).read_text()).get("car", {}).get("orders")]
    CAR_ORDERS = [p for p in CAR_ORDERS if p]  # Table 6.1, read by the synthetic cohort
else:
    HRC_CHARACTERS = config["input"]["hrc"]["characters"]
    HRC_QUESTIONNAIRE = config["input"]["hrc"]["questionnaire"]
    TARGETS = None
    DATA_LABEL = f"{Path(HRC_CHARACTERS).name} and {Path(HRC_QUESTIONNAIRE).name}"

# Rules call the package through the shell, so Snakemake cannot see code changes by itself:
# one job fingerprints the package's sources and data, and every job depends on it.
PROJECT = Path(workflow.basedir)
SOURCES = sorted(
    str(p)
    for pattern in (
        "analysis/*.py", "analysis/data/*.csv", "dnf_core/*.py", "pipeline/*.py", "pipeline/*.yaml"
    )
    for p in PROJECT.glob(pattern)
)
CODE = "results/code_fingerprint.txt"

if config["input"]["interviews"] == "synthetic":
    INTERVIEWS = "data/raw/synthetic/interviews.csv"
else:
    INTERVIEWS = config["input"]["interviews"]

TABLES = list(registry.generic_tables())  # built by the generic `table` rule
COMPARED_TABLES = list(registry.tables())  # every registry table has a comparison CSV
FIGURES = list(registry.figures())
FIGURE_OUTPUTS = [f"reports/figures/{f}.{ext}" for f in FIGURES for ext in ("png", "pdf")]
TABLE_OUTPUTS = [f"reports/tables/{t}.{ext}" for t in TABLES for ext in ("md", "tex", "csv")]



def table_data(wildcards):
    """The dataset a registry table is built from."""
    dataset = registry.entry(wildcards.table).get("dataset", "measures")
    return {
        "interviews": INTERVIEWS,
        "characters": HRC_CHARACTERS,
        "measures": "results/hrc/participant_measures.csv",
        "car": "results/hrc/car_trials.csv",
    }[dataset]


def table_dataset(wildcards):
    return registry.entry(wildcards.table).get("dataset", "measures")


wildcard_constraints:
    table="|".join(TABLES),
    figure="|".join(FIGURES),


# Motion logs of Chapter 4: where they are and what the motion rules make.
MOTION_TABLES = ["samples", "blocks", "picks", "participants"]
MOTION_EXPERIMENTS = ["individual", "dyadic"]
MOTION_CONDITIONS = ["distance", "colour", "colour_distance", "uninstructed"]
SYNTHETIC_MOTION = config["input"]["motion"] == "synthetic"

if SYNTHETIC_MOTION:
    MOTION_DIRS = {e: f"data/raw/synthetic/motion/{e}" for e in MOTION_EXPERIMENTS}
    MOTION_LABEL = f"synthetic motion cohort, seed {SEED}"
else:
    MOTION_DIRS = config["input"]["motion"]
    MOTION_LABEL = " and ".join(f"{e} logs in {Path(d).name}" for e, d in MOTION_DIRS.items())


def motion_logs(experiment):
    return [f"{MOTION_DIRS[experiment]}/{t}.parquet" for t in MOTION_TABLES]


ALL_MOTION_LOGS = [p for e in MOTION_EXPERIMENTS for p in motion_logs(e)]
MOTION_OUTPUTS = (
    [f"results/motion/{e}/fit_input.parquet" for e in MOTION_EXPERIMENTS]
    + [f"reports/tables/table_motion_{t}.{x}" for t in ("cohort", "demographics")
       for x in ("md", "tex", "csv")]
    + [f"reports/figures/fig_motion_{c}.{x}" for c in MOTION_CONDITIONS for x in ("png", "pdf")]
)


# Chapter 4 model fits and their tables: individual models, then the negotiation layer per
# dyadic condition on top of the individual model it extends.
CHAPTER4_MODELS = ["distance", "colour_distance"]
NEGOTIATION_MODEL = {"distance": "distance", "colour": "colour_distance",
                     "colour_distance": "colour_distance"}
CHAPTER4_TABLE_IDS = [
    t for t, e in registry.tables().items() if e.get("rule") == "chapter4_tables"
]
CHAPTER4_TABLES = [
    f"reports/tables/{t}.{x}" for t in CHAPTER4_TABLE_IDS for x in ("md", "tex", "csv")
]
CHAPTER4_COMPARISONS = [f"reports/comparison/{t}.csv" for t in CHAPTER4_TABLE_IDS]
CHAPTER4_FIGURES = [
    f"reports/figures/{f}.{x}" for f in ("fig_3_4", "fig_4_3", "fig_4_4", "fig_4_5")
    for x in ("png", "pdf")
] + ["reports/figures/anim_trial_distance.gif"]
CHAPTER4_OUTPUTS = CHAPTER4_TABLES + CHAPTER4_FIGURES + [
    f"results/chapter4/{m}/{f}"
    for m in CHAPTER4_MODELS + [f"negotiation_{c}" for c in NEGOTIATION_MODEL]
    for f in ("fit.json", "replay.parquet")
]

# What the report shows for Chapter 4 beside its registry tables (built outside the registry).
CHAPTER4_REPORT_TABLES = [
    f"reports/tables/{t}.md" for t in ("table_motion_cohort", "table_motion_demographics")
]
CHAPTER4_REPORT_FIGURES = [
    f"reports/figures/{f}.png"
    for f in ("fig_3_4", "fig_4_3", "fig_4_4", "fig_4_5")
] + [f"reports/figures/fig_motion_{c}.png" for c in MOTION_CONDITIONS]
