"""Bad inputs through the real entry point (the validation steps, as the rules call them):
for each, exit 1 with a message naming the file, the column and the rows; nothing written
to the output directory; no temporary file left behind."""

import numpy as np
import pandas as pd
import pytest

from pipeline.cli.main import main
from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.synthetic.interviews import simulate_interviews
from pipeline.synthetic.motion import MotionSettings, simulate_motion

HRC_FILES = ("characters", "questionnaire", "interviews")


@pytest.fixture(scope="module")
def hrc(cohort, targets):
    characters, questionnaire = cohort
    interviews = simulate_interviews(targets["interviews"], 40, 0.8, seed=3)
    return {"characters": characters, "questionnaire": questionnaire, "interviews": interviews}


@pytest.fixture(scope="module")
def motion():
    small = MotionSettings(individuals_per_condition=1, dyads_per_condition=1)
    return {k: v for k, v in simulate_motion("dyadic", 3, small).items() if k in TABLES}


def _set(column, value, where=None):
    """A change: `value` in `column` at the first row matching `where` (a column, value)."""

    def change(frame):
        frame = frame.copy()
        rows = frame.index if where is None else frame.index[frame[where[0]] == where[1]]
        frame[column] = frame[column].astype(object)
        frame.loc[rows[0], column] = value
        return frame

    return change


def _drop_column(column):
    return lambda frame: frame.drop(columns=column)


def _extra_column(frame):
    return frame.assign(note="x")


def _duplicate_first(frame):
    return pd.concat([frame, frame.iloc[:1]], ignore_index=True)


def _drop_first(frame):
    return frame.iloc[1:].reset_index(drop=True)


def _mixed_session(frame):
    """A participant's session 1 holds both conditions."""
    frame = frame.copy()
    rows = frame.index[
        (frame["participant"] == frame["participant"].iat[0]) & (frame["session_order"] == 2)
    ]
    frame.loc[rows[0], "session_order"] = 1
    return frame


# (file, change, the column the message names; None: the change is about the whole file)
HRC_CASES = {
    "time in ms": ("characters", _set("time_s", 1e12), "time_s"),
    "negative time": ("characters", _set("time_s", -3.0), "time_s"),
    "time not a number": ("characters", _set("time_s", "fast"), "time_s"),
    "session 3": ("characters", _set("session_order", 3), "session_order"),
    "character position 9": ("characters", _set("character_order", 9), "character_order"),
    "unknown character": ("characters", _set("character", "X"), "character"),
    "unknown experiment": ("characters", _set("experiment", "exp9"), "experiment"),
    "condition of another experiment": (
        "characters",
        _set("condition", "wizard", ("experiment", "exp1")),
        "condition",
    ),
    "robot placed more than all": ("characters", _set("blocks_robot", 9), "blocks_robot"),
    "wrong block count": ("characters", _set("blocks_total", 4), "blocks_total"),
    "negative conflicts": ("characters", _set("conflicts", -1), "conflicts"),
    "fractional conflicts": ("characters", _set("conflicts", 1.5), "conflicts"),
    "empty participant": ("characters", _set("participant", ""), "participant"),
    "duplicate row": ("characters", _duplicate_first, None),
    "missing column": ("characters", _drop_column("conflicts"), None),
    "extra column": ("characters", _extra_column, None),
    "two conditions in one session": ("characters", _mixed_session, "condition"),
    "missing character": ("characters", _drop_first, None),
    "Godspeed score 7": ("questionnaire", _set("score", 7), "score"),
    "Godspeed score 2.5": ("questionnaire", _set("score", 2.5), "score"),
    "unknown dimension": ("questionnaire", _set("dimension", "charm"), "dimension"),
    "item 9": ("questionnaire", _set("item", 9), "item"),
    "unknown instrument": ("questionnaire", _set("instrument", "nasa_tlx"), "instrument"),
    "questionnaire participant without task rows": (
        "questionnaire",
        _set("participant", "p_unknown"),
        "participant",
    ),
    "trial 0": ("questionnaire", _set("trial", 0), "trial"),
    "questionnaire condition of another experiment": (
        "questionnaire",
        _set("condition", "wizard", ("experiment", "exp1")),
        "condition",
    ),
    "missing Godspeed answer": ("questionnaire", _drop_first, None),
    "Q1 without its condition": (
        "interviews",
        _set("condition", np.nan, ("question", "Q1")),
        "condition",
    ),
    "Q2 with a condition": (
        "interviews",
        _set("condition", "negotiation", ("question", "Q2")),
        "condition",
    ),
    "unknown code": ("interviews", _set("code", "Delighted"), "code"),
    "unknown question": ("interviews", _set("question", "Q9"), "question"),
    "interview of someone else": ("interviews", _set("participant", "stranger"), "participant"),
}


def _write_hrc(folder, tables) -> dict:
    paths = {name: folder / f"{name}.csv" for name in HRC_FILES}
    for name in HRC_FILES:
        tables[name].to_csv(paths[name], index=False)
    return paths


def _validate_hrc(paths, out) -> int:
    args = ["validate-hrc", *[f"--{n}={paths[n]}" for n in HRC_FILES]]
    return main([*args, "--kind", "real", "--interviews-kind", "real", "--out-dir", str(out)])


def _assert_refused(code, err, folder, out, path, column):
    assert code == 1
    assert str(path) in err
    if column is not None:
        assert f"column {column!r}" in err and "row" in err
    assert not out.exists() or not any(out.iterdir())
    assert not list(folder.rglob("*.tmp*"))


def test_good_hrc_inputs_pass(tmp_path, hrc):
    assert _validate_hrc(_write_hrc(tmp_path, hrc), tmp_path / "out") == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "characters.parquet",
        "interviews.parquet",
        "questionnaire.parquet",
        "sources.json",
    ]


@pytest.mark.parametrize("case", HRC_CASES)
def test_a_bad_hrc_input_is_refused(tmp_path, hrc, capsys, case):
    name, change, column = HRC_CASES[case]
    paths = _write_hrc(tmp_path, {**hrc, name: change(hrc[name])})
    out = tmp_path / "out"
    code = _validate_hrc(paths, out)
    _assert_refused(code, capsys.readouterr().err, tmp_path, out, paths[name], column)


@pytest.mark.parametrize(
    ("case", "text"),
    [("empty file", ""), ("header only", "experiment,participant\n")],
)
def test_an_empty_hrc_file_is_refused(tmp_path, hrc, capsys, case, text):
    paths = _write_hrc(tmp_path, hrc)
    paths["characters"].write_text(text)
    out = tmp_path / "out"
    code = _validate_hrc(paths, out)
    _assert_refused(code, capsys.readouterr().err, tmp_path, out, paths["characters"], None)


def _scaled_time(frame):
    """Samples every 5 ms: a 200 Hz log (the picks scaled alike)."""
    return frame.assign(t=frame["t"] / 2)


def _backwards_time(frame):
    frame = frame.copy()
    frame.loc[5, "t"] = frame.loc[3, "t"]
    return frame


MOTION_CASES = {
    "negative time": ("samples", _set("t", -1.0), "t"),
    "wrist in mm": ("samples", _set("wrist_x", 500.0), "wrist_x"),
    "time going backwards": ("samples", _backwards_time, "t"),
    "unknown agent": ("samples", _set("agent", "p3"), "agent"),
    "pick of block 12": ("picks", _set("block_id", 12), "block_id"),
    "place before grasp": ("picks", _set("t_place", 0.0), "t_place"),
    "unknown segment": ("picks", _set("segment", "z"), "segment"),
    "wrong colour": ("blocks", _set("colour", "green", ("block_id", 1)), "colour"),
    "age 5": ("participants", _set("age", 5), "age"),
    "height in metres": ("participants", _set("height_cm", 1.8), "height_cm"),
    "recorded at 200 Hz": ("samples", _scaled_time, "t"),
}


def _validate_motion(folder, out) -> int:
    args = ["validate-motion", "--experiment", "dyadic", "--logs", str(folder)]
    return main([*args, "--rate-hz", "100", "--kind", "real", "--out-dir", str(out)])


@pytest.mark.parametrize("case", MOTION_CASES)
def test_a_bad_motion_log_is_refused(tmp_path, motion, capsys, case):
    name, change, column = MOTION_CASES[case]
    tables = {**motion, name: change(motion[name])}
    if case == "recorded at 200 Hz":  # consistent picks: only the rate is wrong
        picks = motion["picks"]
        tables["picks"] = picks.assign(t_grasp=picks["t_grasp"] / 2, t_place=picks["t_place"] / 2)
    for table in TABLES:
        write_parquet(tmp_path / f"{table}.parquet", tables[table])
    out = tmp_path / "out"
    code = _validate_motion(tmp_path, out)
    path = tmp_path / f"{name}.parquet"
    _assert_refused(code, capsys.readouterr().err, tmp_path, out, path, column)


def test_a_missing_or_empty_log_is_refused(tmp_path, motion, capsys):
    for table in TABLES:
        write_parquet(tmp_path / f"{table}.parquet", motion[table])
    (tmp_path / "blocks.parquet").write_bytes(b"")
    (tmp_path / "picks.parquet").unlink()
    out = tmp_path / "out"
    code = _validate_motion(tmp_path, out)
    err = capsys.readouterr().err
    assert "blocks.parquet: file is empty" in err and "picks.parquet: file not found" in err
    _assert_refused(code, err, tmp_path, out, tmp_path / "blocks.parquet", None)
