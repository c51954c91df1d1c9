# Shared names for the rules: where the inputs are, what each exhibit rule writes, how
# outputs name their data source, and what each rule's code is (see pipeline/codebase.py).
# Every rule's step runs as `python -m pipeline <step> ... 3>&2 2> {log}`: its stderr goes
# to its log, fd 3 is the console, where long jobs draw progress (pipeline/progress.py).
import json
import sys
from functools import partial
from pathlib import Path

import yaml

from pipeline import registry
from pipeline import workflow as helpers
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from pipeline.errors import InputError
from pipeline.ingest.motion import TABLES as MOTION_TABLES
from pipeline.measures.motion import fit_input_paths
from pipeline.task_geometry import CONDITIONS as MOTION_CONDITIONS
from pipeline.task_geometry import EXPERIMENTS as MOTION_EXPERIMENTS

helpers.prepare_job_environment()
ENV = "../envs/pipeline.yaml"
PROJECT = Path(workflow.basedir)
code = partial(helpers.code, PROJECT)
outputs_of = helpers.outputs_of


SEED = config["seed"]
HRC_SOURCE = config["input"]["hrc"]
# The calibrated cohort is built for the synthetic source and, for its questionnaires and the
# car task, for the closed-loop one; the closed-loop sessions give Experiments 1-2 there.
SYNTHETIC_HRC = HRC_SOURCE in ("synthetic", "closed_loop")
CLOSED_LOOP_HRC = HRC_SOURCE == "closed_loop"
CALIBRATED_CHARACTERS = "data/raw/synthetic/hrc_characters.csv"
CALIBRATED_QUESTIONNAIRE = "data/raw/synthetic/questionnaire_items.csv"
SIMULATED = "exp1 exp2 car" if CLOSED_LOOP_HRC else ""  # experiments whose objective data are sessions

# Raw HRC inputs: read by validate_hrc only (pipeline/rules/inputs.smk); every other job
# reads its typed copies (VALIDATED_HRC). Their kinds go into the validation record.
if SYNTHETIC_HRC:
    HRC_CHARACTERS = (
        "data/raw/closed_loop/hrc_characters.csv" if CLOSED_LOOP_HRC else CALIBRATED_CHARACTERS
    )
    HRC_QUESTIONNAIRE = CALIBRATED_QUESTIONNAIRE
    HRC_KIND = "closed-loop" if CLOSED_LOOP_HRC else "synthetic"
    TARGETS = config["synthetic"]["hrc"]["targets"]
    DATA_LABEL = (
        f"closed-loop sessions with the fitted architecture as the robot (Experiments 1-2, car "
        f"task) and the calibrated synthetic cohort (questionnaires), seed {SEED}"
        if CLOSED_LOOP_HRC
        else f"synthetic cohort, seed {SEED}"
    )
    CAR_ORDERS = yaml.safe_load(Path(TARGETS).read_text()).get("car", {}).get("orders")
else:
    HRC_CHARACTERS = HRC_SOURCE["characters"]
    HRC_QUESTIONNAIRE = HRC_SOURCE["questionnaire"]
    HRC_KIND = "real"
    TARGETS = None
    DATA_LABEL = f"{HRC_CHARACTERS} and {HRC_QUESTIONNAIRE}"

if config["input"]["interviews"] == "synthetic":
    INTERVIEWS = "data/raw/synthetic/interviews.csv"
    INTERVIEWS_KIND = "synthetic"
    INTERVIEWS_LABEL = f"synthetic interview codes, seed {SEED}"
else:
    INTERVIEWS = config["input"]["interviews"]
    INTERVIEWS_KIND = "real"
    INTERVIEWS_LABEL = INTERVIEWS

VALIDATED_HRC = {
    name: f"results/inputs/hrc/{name}.parquet"
    for name in ("characters", "questionnaire", "interviews")
}
HRC_SOURCES = "results/inputs/hrc/sources.json"

TABLES = list(registry.generic_tables())
FIGURES = list(registry.generic_figures())
TABLE_OUTPUTS = outputs_of(registry.generic_tables())
FIGURE_OUTPUTS = outputs_of(registry.generic_figures())
EXHIBIT_OUTPUTS = outputs_of(registry.tables() | registry.figures())
COMPARISONS = [
    f"reports/comparison/{t}.csv" for t, e in registry.tables().items() if registry.compared(e)
]
DATASETS = {
    "interviews": VALIDATED_HRC["interviews"],
    "characters": VALIDATED_HRC["characters"],
    "measures": "results/hrc/participant_measures.csv",
    "car": "results/hrc/car_trials.csv",
    "reported": config["reported"],
}
DATASET_LABELS = dict.fromkeys(DATASETS, DATA_LABEL) | {
    "interviews": INTERVIEWS_LABEL,
    "reported": "counts printed in the thesis (data/reported/thesis_numbers.csv), not data",
}
exhibit_data = partial(helpers.of_dataset, DATASETS)
exhibit_label = partial(helpers.of_dataset, DATASET_LABELS)


wildcard_constraints:
    table="|".join(TABLES),
    figure="|".join(FIGURES),


# Motion logs of Chapter 4: where they are and how their exhibits name them.
SYNTHETIC_MOTION = config["input"]["motion"] == "synthetic"

# Raw logs are read by validate_motion only; every other job reads the typed copies.
if SYNTHETIC_MOTION:
    RAW_MOTION_DIRS = {e: f"data/raw/synthetic/motion/{e}" for e in MOTION_EXPERIMENTS}
    MOTION_KIND = "synthetic"
    MOTION_LABEL = f"synthetic motion cohort, seed {SEED}"
else:
    RAW_MOTION_DIRS = config["input"]["motion"]
    MOTION_KIND = "real"
    MOTION_LABEL = " and ".join(f"{e} logs in {d}" for e, d in RAW_MOTION_DIRS.items())

# The comparisons computed from real inputs: the ledger marks their rows' input real, and a
# claim's data rows are evidence only when all of them are (pipeline/reproduction/claims.py).
INPUT_KINDS = {"hrc": HRC_KIND, "interviews": INTERVIEWS_KIND, "motion": MOTION_KIND}
REAL_COMPARISONS = [
    f"reports/comparison/{t}.csv"
    for t, e in registry.tables().items()
    if registry.compared(e) and INPUT_KINDS.get(registry.input_of(e)) == "real"
]

MOTION_DIRS = {e: f"results/inputs/motion/{e}" for e in MOTION_EXPERIMENTS}
MOTION_SOURCES = [f"{d}/sources.json" for d in MOTION_DIRS.values()]
raw_motion_logs = partial(helpers.motion_logs, RAW_MOTION_DIRS)
motion_logs = partial(helpers.motion_logs, MOTION_DIRS)
ALL_MOTION_LOGS = [p for e in MOTION_EXPERIMENTS for p in motion_logs(e)]
ALL_RAW_MOTION_LOGS = [p for e in MOTION_EXPERIMENTS for p in raw_motion_logs(e)]
FIT_INPUTS = [f"results/motion/{e}/fit_input.parquet" for e in MOTION_EXPERIMENTS]
# What the fitting-input steps write per experiment, Chapter 4's only motion input: the
# labelled samples, the blocks and picks, and (dyads) their interaction per trial.
FIT_INPUT_DIR = {e: f"results/motion/{e}" for e in MOTION_EXPERIMENTS}


def fit_input(experiment: str, interaction: bool = False) -> list[str]:
    return [str(p) for p in fit_input_paths(FIT_INPUT_DIR[experiment], interaction).values()]


# The content of the real inputs, a parameter of the jobs that read their validated copies
# (pipeline/workflow.py: content_digest); synthetic inputs are outputs of seeded rules.
try:
    HRC_DIGEST = helpers.content_digest(
        {"input.hrc": [HRC_CHARACTERS, HRC_QUESTIONNAIRE] if HRC_KIND == "real" else []}
        | {"input.interviews": [INTERVIEWS] if INTERVIEWS_KIND == "real" else []}
    )
    MOTION_DIGEST = helpers.content_digest(
        {"input.motion": ALL_RAW_MOTION_LOGS if MOTION_KIND == "real" else []}
    )
except InputError as err:
    sys.exit(f"error: {err}")

# Chapter 4 fits: the config values a fit uses (the chosen profile resolved), its seeded
# replicates, and the pinned starting parameters per fit (with their provenance), if any.
_CHAPTER4 = config["chapter4"]
CHAPTER4_SETTINGS = {
    "profile": _CHAPTER4["profile"],
    "optimiser": _CHAPTER4["profiles"][_CHAPTER4["profile"]],
    "grid_cell_m": _CHAPTER4["grid_cell_m"],
    "train_share": _CHAPTER4["train_share"],
    "substeps": _CHAPTER4["substeps"],
    "bounds": _CHAPTER4["bounds"],
    "negotiation_training": _CHAPTER4["negotiation_training"],
}
REPLICATES = list(range(1, _CHAPTER4["replicates"] + 1))
# The reference fits the project ships (pipeline/chapter4/reference.py): their provenance
# lists their files.
REFERENCE_FITS_DIR = "data/chapter4/reference_fits"
_PROVENANCE = Path(REFERENCE_FITS_DIR, "provenance.yaml")
if not _PROVENANCE.is_file():
    sys.exit(
        f"error: {_PROVENANCE} is missing: the shipped reference fits are part of the "
        "project's data (run from a checkout's root, or copy data/chapter4 beside data/reported)"
    )
_SHIPPED = yaml.safe_load(_PROVENANCE.read_text())
REFERENCE_FITS = [f"{REFERENCE_FITS_DIR}/{f}" for f in ["provenance.yaml", *_SHIPPED["fits"]]]
START_FILE = _CHAPTER4["start"]
STARTS = yaml.safe_load(Path(START_FILE).read_text())["fits"] if START_FILE else {}
start_of = partial(helpers.start_argument, STARTS, START_FILE)
fits_of = partial(helpers.fits_of, REPLICATES)
ALL_FITS = [*INDIVIDUAL_MODELS, *(f"negotiation_{k}" for k in NEGOTIATION_LAYERS)]
FITS = fits_of(ALL_FITS) + fits_of(ALL_FITS, "replay.parquet")

# Parameter recovery (config chapter4.recovery, with the fits' grid and split).
_RECOVERY = _CHAPTER4["recovery"]
RECOVERY_SETS = list(range(1, _RECOVERY["sets"] + 1))
RECOVERY_SETTINGS = {
    **{k: v for k, v in _RECOVERY.items() if k != "profile"},
    "optimiser": _CHAPTER4["profiles"][_RECOVERY["profile"]],
    "grid_cell_m": _CHAPTER4["grid_cell_m"],
    "train_share": _CHAPTER4["train_share"],
    "downsample": config["motion"]["downsample"],
    "substeps": _CHAPTER4["substeps"],
    "bounds": _CHAPTER4["bounds"]["policy"],
}

# Section 4.10's networks (config ann, its profile resolved to `budget`), on the DNF's split.
_ANN = config["ann"]
ANN_SETTINGS = {
    **{k: v for k, v in _ANN.items() if k != "profiles"},
    "budget": _ANN["profiles"][_ANN["profile"]],
}
ANN_SPLIT = {k: _CHAPTER4[k] for k in ("grid_cell_m", "train_share")}
ANN_RUNS = [f"results/chapter4/ann/{n}_{e}.json" for n in ("mlp", "lstm") for e in MOTION_EXPERIMENTS]
