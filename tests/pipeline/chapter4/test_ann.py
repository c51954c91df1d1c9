"""Section 4.10's networks: inputs without leaks, the DNF's split, learning, determinism, and
Tables 4.4-4.5 keyed like the printed numbers."""

import json
import statistics

import numpy as np
import pandas as pd
import pytest

from dnf_core.policies import Scenes
from pipeline import registry
from pipeline.chapter4.ann import Budget, search_mlp, train_and_predict, validation_trials
from pipeline.chapter4.ann_features import sample_features, sample_rows, windows
from pipeline.chapter4.fit import accuracy_summary, split_groups
from pipeline.chapter4.scenes import TrialIndex
from pipeline.cli.main import main
from pipeline.exhibits.chapter4.networks import table_4_4
from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.reproduction.compare import compare, read_reported
from pipeline.synthetic.motion import MotionSettings, simulate_motion

SEED = 11
THESIS_MLP = {"layers": 4, "nodes": 64, "l2": 0.01, "dropout": 0.2, "batch": 512}
SPLIT = {"grid_cell_m": 0.03, "train_share": 0.667}


def one_block_scenes(n_trials=40, n_samples=40, seed=0) -> Scenes:
    """Trials where exactly one block is on the table at each sample, the label being that
    block: a labelling any working classifier learns."""
    rng = np.random.default_rng(seed)
    on = rng.integers(0, 7, size=(n_trials, n_samples))
    present = np.zeros((n_trials, n_samples, 7), dtype=bool)
    present[np.arange(n_trials)[:, None], np.arange(n_samples)[None, :], on] = True
    blocks = rng.uniform(0, 27, size=(n_trials, 7, 2))
    wrist = rng.uniform(0, 27, size=(n_trials, n_samples, 2))
    valid = np.ones((n_trials, n_samples), dtype=bool)
    return Scenes((27, 40), blocks, present, wrist, valid, on + 1)


def test_a_window_holds_only_past_and_present_samples():
    scenes = one_block_scenes(n_trials=3, n_samples=12)
    features = np.broadcast_to(np.arange(12.0)[None, :, None], (3, 12, 5))  # value = sample
    t, s = sample_rows(scenes, np.arange(3))
    X = windows(features, t, s, width=8)
    assert X.shape == (36, 9, 5)
    assert (X[:, -1, 0] == s).all()  # the present sample closes the window
    assert (X[..., 0] <= s[:, None]).all()  # nothing later than it
    assert (X[s == 3][0, :, 0] == [0, 0, 0, 0, 0, 0, 1, 2, 3]).all()  # start padded


def test_features_are_presence_positions_and_wrist():
    scenes = one_block_scenes(n_trials=2, n_samples=4)
    features = sample_features(scenes)
    assert features.shape == (2, 4, 7 + 14 + 2)
    assert (features[..., :7] == scenes.present).all()
    assert np.allclose(features[..., -2:], scenes.wrist / np.array([27, 40]))


def test_early_stopping_holds_out_training_trials_only():
    train = np.array([0, 2, 3, 5, 8, 9, 11, 12, 14, 15])
    held = validation_trials(train, 0.1, seed=3)
    assert len(held) == 1 and set(held) <= set(train)
    assert len(validation_trials(train, 0.3, seed=3)) == 3


@pytest.mark.parametrize(
    "network, hyper",
    [
        ("mlp", {"layers": 2, "nodes": 32, "l2": 0.0001, "dropout": 0.0, "batch": 64}),
        ("lstm", {"units": [16], "dense": 16, "dropout": 0.0, "window": 2, "batch": 64}),
    ],
)
def test_a_network_learns_a_trivially_learnable_labelling(network, hyper):
    scenes = one_block_scenes()
    index = TrialIndex(
        pd.DataFrame({"group": [f"g{k}" for k in range(40)], "trial": "t", "agent": "p1"})
    )
    split = {f"g{k}": ("train" if k < 30 else "test") for k in range(40)}
    budget = Budget(runs=1, max_epochs=60, patience=60, validation_share=0.1)
    predictions, _ = train_and_predict(network, scenes, np.arange(30), hyper, budget, seed=1)
    assert accuracy_summary(predictions, scenes, index, split)["test"]["mean"] > 95


def test_the_search_tries_grid_points_and_returns_the_best_it_found():
    scenes = one_block_scenes(n_trials=12, n_samples=20)
    t, s = sample_rows(scenes, np.arange(12))
    X = sample_features(scenes)[t, s].astype(np.float32)
    space = {"layers": [1, 2], "nodes": [8, 16], "l2": [0.001], "dropout": [0.0], "batch": [64]}
    found = search_mlp(X, scenes.labels[t, s], t, space, 2, 2, 1, 1, seed=5)
    assert len(found["tried"]) == 2
    assert found["best"]["layers"] in (1, 2) and found["best"]["nodes"] in (8, 16)
    top = max(found["tried"], key=lambda c: c["cv_accuracy"])
    assert found["best"] == {k: v for k, v in top.items() if k != "cv_accuracy"}


@pytest.fixture(scope="module")
def individual_inputs(tmp_path_factory):
    """A small individual cohort through the pipeline's own validation and fit-input steps."""
    raw = tmp_path_factory.mktemp("raw")
    logs = simulate_motion("individual", SEED, MotionSettings(individuals_per_condition=3))
    for name in TABLES:
        write_parquet(raw / f"{name}.parquet", logs[name])
    validated = raw.parent / "validated"
    assert (
        main(
            [
                "validate-motion",
                "--experiment",
                "individual",
                "--logs",
                str(raw),
                "--rate-hz",
                "100",
                "--kind",
                "synthetic",
                "--out-dir",
                str(validated),
            ]
        )
        == 0
    )
    fit_input = raw.parent / "fit_input"
    assert (
        main(
            [
                "motion-fit-input",
                "--logs",
                str(validated),
                "--factor",
                "15",
                "--out-dir",
                str(fit_input),
            ]
        )
        == 0
    )
    search = raw.parent / "search.json"
    search.write_text(json.dumps({"best": THESIS_MLP}))
    return validated, fit_input, search


def _fit_ann(inputs, out):
    validated, fit_input, search = inputs
    ann = {
        "profile": "test",
        "budget": {"runs": 1, "max_epochs": 2, "search": {}},
        "patience": 20,
        "validation_share": 0.1,
    }
    return main(
        [
            "fit-ann",
            "--network",
            "mlp",
            "--experiment",
            "individual",
            "--search",
            str(search),
            "--fit-input",
            str(fit_input),
            "--seed",
            str(SEED),
            "--settings",
            json.dumps(SPLIT),
            "--ann",
            json.dumps(ann),
            "--out",
            str(out),
        ]
    )


def test_runs_use_the_dnf_split_and_a_seed_gives_the_same_bytes(individual_inputs, tmp_path):
    assert _fit_ann(individual_inputs, tmp_path / "a.json") == 0
    assert _fit_ann(individual_inputs, tmp_path / "b.json") == 0
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    result = json.loads((tmp_path / "a.json").read_text())
    for condition, cell in result["conditions"].items():
        groups = sorted(cell["split"])
        assert cell["split"] == split_groups(groups, SEED, SPLIT["train_share"]), condition
        assert cell["runs"][0]["accuracy"]["test"]["n"] == list(cell["split"].values()).count(
            "test"
        )


def _run(accuracies: dict) -> dict:
    return {"accuracy": {p: {"mean": a, "sd": 1.0, "n": 4} for p, a in accuracies.items()}}


def test_table_4_4_is_the_mean_and_sd_over_runs_keyed_like_the_printed_numbers(root):
    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    runs = []
    for network in ("mlp", "lstm"):
        for experiment in ("individual", "dyadic"):
            conditions = {
                c: {"runs": [_run({"train": 80 + k, "test": 60 - 2 * k + i}) for k in range(3)]}
                for i, c in enumerate(("distance", "colour", "colour_distance"))
            }
            runs.append(
                {
                    "network": network,
                    "experiment": experiment,
                    "profile": "p",
                    "budget": {"runs": 3, "max_epochs": 1},
                    "hyper_parameters": {},
                    "conditions": conditions,
                }
            )
    search = {"search": {"iterations": 1, "folds": 2}, "best": THESIS_MLP}
    built = table_4_4(
        runs, search, reported, registry.precision_of("ann_tables")["network_accuracy"]
    )
    compared = compare(reported, "4.4", built.values)
    assert len(compared) == 48 and (compared["verdict"] != "not-recomputed").all()
    cell = built.values.set_index(["row", "column"])["value"]
    assert cell[("lstm/dyadic/test", "colour")] == pytest.approx(statistics.mean([61, 59, 57]))
    assert cell[("lstm/dyadic/test", "colour/sd")] == pytest.approx(statistics.stdev([61, 59, 57]))
