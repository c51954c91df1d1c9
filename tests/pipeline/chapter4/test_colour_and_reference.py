"""The Colour policy scored alone, and the provenance of the shipped reference fits."""

import numpy as np
import pandas as pd
import yaml

from dnf_core.colour_policy import ColourFieldSettings
from dnf_core.policies import NO_BLOCK, Scenes
from pipeline.chapter4.colour import colour_predictions
from pipeline.chapter4.reference import provenance_note, read_shipped, ship
from pipeline.chapter4.result import FitResult


def _scenes(present_rows, labels) -> Scenes:
    present = np.array(present_rows, bool)[None]  # (1, S, 7)
    samples = present.shape[1]
    return Scenes(
        (27, 40),
        np.zeros((1, 7, 2)),
        np.repeat(present, 1, axis=0),
        np.zeros((1, samples, 2)),
        np.ones((1, samples), bool),
        np.array([labels]),
    )


def test_the_colour_policy_alone_is_right_when_the_next_block_has_its_colour():
    # blocks 1-2 blue, 3 black, 4-5 red, 6-7 green; the order blue, black, red, green
    everything = [True] * 7
    no_blue = [False, False, True, True, True, True, True]
    last_green = [False] * 6 + [True]
    rows = [everything] * 3 + [no_blue] * 3 + [last_green] * 3
    labels = [2] * 3 + [5] * 3 + [NO_BLOCK] * 3  # blue, then red (black skipped), then none
    predicted = colour_predictions(_scenes(rows, labels), ColourFieldSettings())[0]
    assert predicted[2] == 2  # blue selected, the next block is blue: right
    assert predicted[5] == 3  # black selected but red comes next: a black block, wrong
    assert predicted[8] == 7  # green is left and the participant is done: wrong
    assert (predicted[[2, 5, 8]] == np.array(labels)[[2, 5, 8]]).tolist() == [True, False, False]


def _fit(model: str, replicate: int) -> FitResult:
    return FitResult(
        model=model, replicate=replicate, seed=replicate, profile="thorough", optimiser={},
        generations=1, evaluations=10, train_error=0.4, parameters={"tau": 1.0}, split={},
    )  # fmt: skip


def test_shipped_fits_say_whether_this_runs_cohort_is_theirs(tmp_path):
    runs = tmp_path / "results"
    paths = []
    for model in ("distance", "negotiation_distance"):
        for k in (1, 2):
            path = runs / model / f"r{k}" / "fit.json"
            path.parent.mkdir(parents=True)
            path.write_text(_fit(model, k).to_json())
            paths.append(path)
    inputs = {"individual": tmp_path / "i.parquet", "dyadic": tmp_path / "d.parquet"}
    for k, p in enumerate(inputs.values()):
        pd.DataFrame({"t": [0.0, 0.01 * (k + 1)], "wrist_x": [0.1, 0.2]}).to_parquet(p)
    about = {"profile": "thorough", "optimiser": "IPOP-CMA-ES, 2000 evaluations",
             "replicates": 2, "commit": "a" * 40, "config": "config/config.yaml",
             "command": "snakemake ...", "minutes": 50.0, "machine": "a CPU"}  # fmt: skip
    out = tmp_path / "shipped"
    ship(paths, inputs, out, about)
    provenance, fits = read_shipped(out)
    assert sorted(fits) == ["distance", "negotiation_distance"]
    assert [f.replicate for f in fits["distance"]] == [1, 2]
    assert yaml.safe_load((out / "provenance.yaml").read_text())["commit"] == "a" * 40
    assert "are the ones they were fitted to" in provenance_note(provenance, inputs)
    pd.DataFrame({"t": [0.0, 0.02], "wrist_x": [0.1, 0.25]}).to_parquet(inputs["dyadic"])
    assert "are NOT the ones" in provenance_note(provenance, inputs)
