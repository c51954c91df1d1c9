"""Every dataset shape builds every table, the ledger and the claims: 6 to 40 participants
per experiment, with and without the car task, each HRC experiment missing in turn. Cells
the data cannot give are n/a with the reason, and the ledger never fails (a 12-participant
dataset without the car task once built every table and then stopped at the ledger).

The steps' own functions run in-process (the `table` step's build and compare, the `ledger`
step's ledger and claims); a Snakemake run per shape would take minutes each."""

import pandas as pd
import pytest
import yaml

from pipeline import registry
from pipeline.errors import NoData
from pipeline.exhibits.build import build
from pipeline.exhibits.table import not_available
from pipeline.measures.hrc import car_trials, participant_measures
from pipeline.reproduction import claims, ledger
from pipeline.reproduction.compare import calibrated_rows, compare, read_reported
from pipeline.synthetic.shapes import SHAPES, shape_cohort
from tests.conftest import ROOT

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


@pytest.fixture(scope="module")
def reported():
    return read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")


def _dataset(targets: dict, name: str) -> dict:
    orders = pd.read_csv(ROOT / targets["car"]["orders"])
    hrc, interviews = CONFIG["synthetic"]["hrc"], CONFIG["synthetic"]["interviews"]
    cohort = shape_cohort(
        name, targets, orders, hrc["within_subject_correlation"], interviews["agreement"], 7
    )
    characters, questionnaire = cohort["characters"], cohort["questionnaire"]
    return {
        "measures": participant_measures(characters, questionnaire),
        "interviews": cohort["interviews"],
        "characters": characters,
        "car": car_trials(characters, questionnaire),
    }


@pytest.mark.parametrize("name", SHAPES)
def test_every_shape_builds_its_tables_the_ledger_and_the_claims(name, targets, reported):
    n, car, missing = SHAPES[name]
    data = _dataset(targets, name)
    absent = set(missing) | (set() if car else {"car"})
    comparisons = []
    for table_id, entry in registry.generic_tables().items():
        if entry.get("builder") == "bayes_estimation":
            continue  # PyMC: minutes of sampling; its small-n case is in its own tests
        try:
            built = build(entry, data, 0.05, registry.run_options(entry, CONFIG))
        except NoData as reason:
            assert entry["experiment"] in absent, (table_id, str(reason))
            built = not_available(str(reason))
        else:
            assert entry["experiment"] not in absent, table_id
            assert not built.display.empty, table_id
        keys = entry["reported"] if isinstance(entry["reported"], list) else [entry["reported"]]
        comparisons += [
            compare(reported, key, built.values, calibrated_rows(targets, key, (), entry))
            for key in keys
        ]
    simulated = pd.concat(comparisons, ignore_index=True).assign(input="simulated")
    rows = ledger.build(reported, simulated)
    judged = claims.verdicts(
        claims.read_claims(ROOT / CONFIG["claims"]), reported, rows, None, 0.05
    )
    text = ledger.markdown(rows, f"synthetic cohort, {n} per experiment", judged)
    assert len(judged) >= 25 and judged["verdict"].notna().all()
    assert "## Summary" in text
    # what the data lack is never recomputed, and never a match
    judged_rows = rows[rows["verdict"].isin(["match", "differs"])]
    of_absent = judged_rows[
        judged_rows["table"].isin(_tables_of(absent)) & (judged_rows["kind"] == "data")
    ]
    assert of_absent.empty, of_absent[["table", "row", "column"]].head().to_dict("records")
    # a smaller cohort cannot reach every calibrated number, and the ledger says so
    constructed = rows[rows["kind"] == "by-construction"]
    assert (constructed["verdict"] == "match").any()
    if n != 40:
        assert (constructed["verdict"] == "differs").any()


def _tables_of(experiments: set[str]) -> set[str]:
    """The thesis tables whose numbers only the given experiments' data give (Section 5.9's
    text, say, holds numbers of both HRC experiments)."""
    keys: dict[bool, set[str]] = {True: set(), False: set()}
    for entry in registry.generic_tables().values():
        reported = entry["reported"] if isinstance(entry["reported"], list) else [entry["reported"]]
        keys[entry["experiment"] in experiments] |= set(reported)
    return keys[True] - keys[False]
