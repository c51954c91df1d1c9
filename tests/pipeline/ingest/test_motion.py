"""Motion-log ingest: every malformed input stops with a message naming file, column, rows."""

import json

import numpy as np
import pandas as pd
import pytest

from pipeline.cli.main import main
from pipeline.errors import InputError
from pipeline.ingest.motion import TABLES, read_motion_logs, write_parquet
from pipeline.synthetic.motion import MotionSettings, simulate_motion

SMALL = MotionSettings(individuals_per_condition=1, dyads_per_condition=1)


@pytest.fixture(scope="module")
def dyadic():
    return {k: v for k, v in simulate_motion("dyadic", 3, SMALL).items() if k in TABLES}


def write(tmp_path, tables, **changed):
    paths = {name: tmp_path / f"{name}.parquet" for name in TABLES}
    for name in TABLES:
        write_parquet(paths[name], changed.get(name, tables[name]))
    return paths


def error_of(tmp_path, tables, **changed) -> str:
    paths = write(tmp_path, tables, **changed)
    with pytest.raises(InputError) as err:
        read_motion_logs(paths)
    return str(err.value)


def test_clean_logs_pass(tmp_path, dyadic):
    tables = read_motion_logs(write(tmp_path, dyadic))
    assert len(tables["samples"]) == len(dyadic["samples"])


def test_missing_column(tmp_path, dyadic):
    message = error_of(tmp_path, dyadic, picks=dyadic["picks"].drop(columns="segment"))
    assert "picks.parquet" in message and "missing ['segment']" in message


def test_wrong_dtype(tmp_path, dyadic):
    samples = dyadic["samples"].astype({"wrist_x": str})
    samples.loc[4, "wrist_x"] = "left"
    message = error_of(tmp_path, dyadic, samples=samples)
    assert "samples.parquet: column 'wrist_x': rows 5:" in message and "left" in message


def test_unknown_block_id(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    picks.loc[2, "block_id"] = 9
    message = error_of(tmp_path, dyadic, picks=picks)
    assert "picks.parquet: column 'block_id': rows 3:" in message and "found 9" in message


def test_block_picked_twice(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    picks.loc[1, "block_id"] = picks.loc[0, "block_id"]
    message = error_of(tmp_path, dyadic, picks=picks)
    assert "duplicate keys at rows 1, 2" in message and "['group', 'trial', 'block_id']" in message


def test_pick_by_unknown_agent(tmp_path, dyadic):
    people = dyadic["participants"]
    group = dyadic["picks"].loc[0, "group"]
    message = error_of(
        tmp_path,
        dyadic,
        participants=people[~((people["group"] == group) & (people["role"] == "p2"))],
    )
    assert "picks.parquet: column 'agent'" in message and "an agent of the group" in message


def test_time_not_increasing(tmp_path, dyadic):
    samples = dyadic["samples"].copy()
    samples.loc[10, "t"] = samples.loc[8, "t"]
    message = error_of(tmp_path, dyadic, samples=samples)
    assert "column 't': rows 11:" in message and "strictly increasing" in message


def test_nan_in_a_key(tmp_path, dyadic):
    samples = dyadic["samples"].copy()
    samples["group"] = samples["group"].astype(object)
    samples.loc[[5, 6], "group"] = None
    message = error_of(tmp_path, dyadic, samples=samples)
    assert "column 'group': rows 6, 7: empty values" in message


def test_empty_file(tmp_path, dyadic):
    paths = write(tmp_path, dyadic)
    paths["blocks"].write_bytes(b"")
    with pytest.raises(InputError, match=r"blocks.parquet: file is empty"):
        read_motion_logs(paths)


def test_table_without_rows(tmp_path, dyadic):
    message = error_of(tmp_path, dyadic, picks=dyadic["picks"].iloc[:0])
    assert "picks.parquet: no data rows" in message


def test_not_parquet(tmp_path, dyadic):
    paths = write(tmp_path, dyadic)
    paths["samples"].write_text("group,trial\nD01,H\n")
    with pytest.raises(InputError, match=r"samples.parquet: not a readable Parquet file"):
        read_motion_logs(paths)


def test_millimetres_instead_of_metres(tmp_path, dyadic):
    samples = dyadic["samples"].copy()
    samples[["wrist_x", "wrist_y", "wrist_z"]] *= 1000
    message = error_of(tmp_path, dyadic, samples=samples)
    assert "column 'wrist_x'" in message and "look like mm" in message


def test_place_before_grasp(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    picks.loc[3, "t_place"] = picks.loc[3, "t_grasp"] - 0.1
    message = error_of(tmp_path, dyadic, picks=picks)
    assert "column 't_place': rows 4:" in message and "t_place after t_grasp" in message


def test_segment_not_in_character(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    row = picks.index[picks["trial"] == "H"][0]
    picks.loc[row, "segment"] = "a"  # H has no segment a
    message = error_of(tmp_path, dyadic, picks=picks)
    assert "column 'segment'" in message and "a segment of the trial's character" in message


def test_wrong_colour_for_block(tmp_path, dyadic):
    blocks = dyadic["blocks"].copy()
    blocks.loc[blocks["block_id"] == 3, "colour"] = "blue"
    message = error_of(tmp_path, dyadic, blocks=blocks)
    assert "blocks.parquet: column 'colour'" in message and "3 black" in message


def test_missing_block_of_a_trial(tmp_path, dyadic):
    blocks = dyadic["blocks"]
    picks = dyadic["picks"].query("group == 'D01' and trial == 'H'")
    unpicked = set(range(1, 8)) - set(picks["block_id"])
    trial = (blocks["group"] == "D01") & (blocks["trial"] == "H")
    drop = blocks.index[trial & blocks["block_id"].isin(unpicked)][:1]
    assert len(drop) == 1
    message = error_of(tmp_path, dyadic, blocks=blocks.drop(drop))
    assert "blocks.parquet: column 'block_id'" in message and "all 7 blocks" in message


def test_two_blocks_in_one_hand(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    own = picks.index[(picks["trial"] == "H") & (picks["agent"] == picks.loc[0, "agent"])]
    first, second = own[0], own[1]
    picks.loc[second, "t_grasp"] = (picks.loc[first, "t_grasp"] + picks.loc[first, "t_place"]) / 2
    message = error_of(tmp_path, dyadic, picks=picks)
    assert "one block in a hand at a time" in message and f"rows {second + 1}" in message


def test_incomplete_character(tmp_path, dyadic):
    message = error_of(tmp_path, dyadic, picks=dyadic["picks"].drop(index=[0]))
    assert "one pick per segment of the character" in message


def test_age_and_height_units(tmp_path, dyadic):
    people = dyadic["participants"].copy()
    people["height_cm"] = people["height_cm"] / 100
    message = error_of(tmp_path, dyadic, participants=people)
    assert "participants.parquet: column 'height_cm'" in message and "(metres?)" in message


def test_several_problems_reported_together(tmp_path, dyadic):
    picks = dyadic["picks"].copy()
    picks.loc[0, "block_id"] = 0
    samples = dyadic["samples"].copy()
    samples.loc[0, "agent"] = "p3"
    message = error_of(tmp_path, dyadic, picks=picks, samples=samples)
    assert (
        "samples.parquet: column 'agent'" in message
        and "picks.parquet: column 'block_id'" in message
    )


def _validate(tmp_path, rate_hz=100) -> tuple[int, object]:
    out = tmp_path / "out"
    args = ["validate-motion", "--experiment", "dyadic", "--logs", str(tmp_path)]
    args += ["--rate-hz", str(rate_hz), "--kind", "real", "--out-dir", str(out)]
    return main(args), out


def test_cli_bad_logs_write_nothing(tmp_path, dyadic, capsys):
    picks = dyadic["picks"].copy()
    picks.loc[0, "block_id"] = 12
    write(tmp_path, dyadic, picks=picks)
    code, out = _validate(tmp_path)
    assert code == 1 and "found 12" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())


def test_cli_good_logs_give_typed_copies_and_their_record(tmp_path, dyadic):
    paths = write(tmp_path, dyadic)
    code, out = _validate(tmp_path)
    assert code == 0
    record = json.loads((out / "sources.json").read_text())
    assert [r["path"] for r in record] == [str(paths[n]) for n in TABLES]
    assert {r["kind"] for r in record} == {"real"}
    copy = pd.read_parquet(out / "samples.parquet")
    pd.testing.assert_frame_equal(copy, read_motion_logs(paths)["samples"])


def test_a_log_at_another_rate_is_refused(tmp_path, dyadic, capsys):
    samples = dyadic["samples"].assign(t=dyadic["samples"]["t"] / 2)  # 200 Hz
    picks = dyadic["picks"].assign(
        t_grasp=dyadic["picks"]["t_grasp"] / 2, t_place=dyadic["picks"]["t_place"] / 2
    )
    write(tmp_path, dyadic, samples=samples, picks=picks)
    code, out = _validate(tmp_path)
    err = capsys.readouterr().err
    assert code == 1 and "samples.parquet: column 't'" in err
    assert "every 5 ms; expected 10 ms" in err and "motion.rate_hz" in err
    assert not out.exists() or not any(out.iterdir())
    assert _validate(tmp_path, rate_hz=200)[0] == 0  # the rate set: accepted


def test_nan_wrist_samples_are_allowed(tmp_path, dyadic):
    assert dyadic["samples"]["wrist_x"].isna().any()  # dropouts are part of the data
    assert np.isfinite(dyadic["samples"]["t"]).all()
    read_motion_logs(write(tmp_path, dyadic))


def test_reading_keeps_row_order(tmp_path, dyadic):
    tables = read_motion_logs(write(tmp_path, dyadic))
    pd.testing.assert_frame_equal(
        tables["picks"].reset_index(drop=True), dyadic["picks"], check_dtype=False
    )
