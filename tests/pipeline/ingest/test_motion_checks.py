"""Cross-checks of motion logs: a swapped slot, an empty participant and a lost wrist track
are caught at validation, with the file, column, rows and what was expected."""

import json

import numpy as np
import pandas as pd
import pytest

from pipeline.cli.main import main
from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.ingest.motion_checks import LostLimits, check_lost_tracks, lost_shares
from pipeline.ingest.sources import input_warnings
from pipeline.synthetic.motion import MotionSettings, simulate_motion

SMALL = MotionSettings(individuals_per_condition=1, dyads_per_condition=1)


@pytest.fixture(scope="module")
def dyadic():
    return {k: v for k, v in simulate_motion("dyadic", 3, SMALL).items() if k in TABLES}


def _validate(tmp_path, tables, experiment="dyadic", lost=None):
    logs, out = tmp_path / "logs", tmp_path / "out"
    for name in TABLES:
        write_parquet(logs / f"{name}.parquet", tables[name])
    args = ["validate-motion", "--experiment", experiment, "--logs", str(logs)]
    args += ["--rate-hz", "100", "--kind", "real", "--out-dir", str(out)]
    if lost is not None:
        args += ["--lost-share", json.dumps(lost)]
    return main(args), out


def _nothing_written(out) -> bool:
    return not out.exists() or not any(out.iterdir())


def test_logs_in_the_other_experiments_slot_are_refused(tmp_path, dyadic, capsys):
    code, out = _validate(tmp_path, dyadic, experiment="individual")
    err = capsys.readouterr().err
    assert code == 1 and "samples.parquet: column 'experiment': rows 1, 2, 3" in err
    assert "expected 'individual'" in err and "found dyadic" in err and "swapped" in err
    assert _nothing_written(out)


def test_a_participant_without_samples_or_picks_is_refused(tmp_path, dyadic, capsys):
    extra = dyadic["participants"].iloc[[0]].assign(id="D99-p1", group="D99")
    people = pd.concat([dyadic["participants"], extra], ignore_index=True)
    code, out = _validate(tmp_path, dyadic | {"participants": people})
    err = capsys.readouterr().err
    row = f"rows {len(people)}"
    assert code == 1
    assert f"participants.parquet: column 'id': {row}: participants without a tracked wrist" in err
    assert "without a pick" in err and "(D99-p1)" in err
    assert _nothing_written(out)


def _lose(samples: pd.DataFrame, share: float) -> tuple[pd.DataFrame, tuple]:
    """The first track with the wrist lost over its first `share` of samples."""
    key = tuple(samples.iloc[0][["group", "trial", "agent"]])
    track = np.flatnonzero(
        (samples[["group", "trial", "agent"]] == pd.Series(key, index=["group", "trial", "agent"]))
        .all(axis=1)
        .to_numpy()
    )
    lost = samples.copy()
    lost.loc[track[: int(np.ceil(share * len(track)))], ["wrist_x", "wrist_y", "wrist_z"]] = np.nan
    return lost, key


def test_a_track_lost_from_start_to_end_is_refused(tmp_path, dyadic, capsys):
    samples, (group, trial, agent) = _lose(dyadic["samples"], 1.0)
    code, out = _validate(tmp_path, dyadic | {"samples": samples})
    err = capsys.readouterr().err
    assert code == 1 and "samples.parquet: columns wrist_x, wrist_y, wrist_z: rows 1, 2" in err
    assert f"{group}/{trial}/{agent} 100%" in err and "motion.lost_share.reject" in err
    assert _nothing_written(out)


def test_a_partly_lost_track_is_accepted_with_a_warning_in_the_record(tmp_path, dyadic):
    samples, (group, trial, agent) = _lose(dyadic["samples"], 0.3)
    code, out = _validate(tmp_path, dyadic | {"samples": samples})
    assert code == 0
    records = {r["role"]: r for r in json.loads((out / "sources.json").read_text())}
    warnings = records["motion logs (dyadic): samples"]["warnings"]
    assert len(warnings) == 1 and f"{group}/{trial}/{agent} 3" in warnings[0]
    assert "more than 10%" in warnings[0]
    assert records["motion logs (dyadic): picks"]["warnings"] == []
    # what the report's banner lists: the file, then the warning
    (banner,) = input_warnings(records.values())
    assert banner.startswith(str(tmp_path / "logs" / "samples.parquet") + ": 1 of ")
    # a stricter limit from the config refuses the same logs
    assert _validate(tmp_path, dyadic | {"samples": samples}, lost={"warn": 0.1, "reject": 0.2})[0]


def test_clean_logs_warn_of_nothing(dyadic):
    shares = lost_shares(dyadic["samples"])
    assert (
        shares.max() < 0.1
        and len(shares) == dyadic["samples"].groupby(["group", "trial", "agent"]).ngroups
    )
    assert check_lost_tracks(dyadic["samples"], "samples.parquet", LostLimits()) == []
