"""Schemas of the motion logs (docs/real_data.md) and their checks at ingest.

One set of four Parquet files per experiment: samples (the 100 Hz wrist tracks), blocks
(each trial's initial layout), picks (grasp and place events) and participants. pandera
checks each table; `check_consistency` checks what one table says about another (a pick
of a block the trial does not have, by an agent the dyad does not have, ...). Every
problem is reported as one line naming the file, the column, the rows and the expectation.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pandera.pandas as pa
import pyarrow as pa_arrow
import pyarrow.parquet as pq

from pipeline.characters import SEGMENTS_OF_CHARACTER
from pipeline.errors import InputError
from pipeline.ingest.validation import rows_text, validate
from pipeline.io import atomic_path
from pipeline.task_geometry import (
    AGENTS,
    BLOCK_IDS,
    COLOUR_OF_BLOCK,
    CONDITIONS,
    EXPERIMENTS,
    MOTION_CHARACTERS,
    table_bounds,
)

TABLES = ("samples", "blocks", "picks", "participants")
HANDEDNESS = ("right", "left", "dual")
GENDERS = ("male", "female", "other")
MAX_TRIAL_S = 600.0
_HALF_X, _HALF_Y, _TOP_Z = table_bounds()


def _column(dtype, *checks: pa.Check, nullable: bool = False) -> pa.Column:
    return pa.Column(dtype, checks=list(checks), nullable=nullable, coerce=True)


def _isin(values) -> pa.Check:
    return pa.Check.isin(list(values), error=f"one of {list(values)}")


def _metres(bound: float, axis: str) -> pa.Check:
    return pa.Check(
        lambda s: s.abs() <= bound,
        error=f"metres in the table frame, |{axis}| <= {bound:g} (larger values look like mm)",
    )


_ID = pa.Check.str_length(min_value=1, error="a non-empty id")


def _increasing_time(df: pd.DataFrame) -> pd.Series:
    step = df.groupby(["group", "trial", "agent"], sort=False)["t"].diff()
    return step.isna() | (step > 0)


def _one_condition_per_group(df: pd.DataFrame) -> pd.Series:
    counts = df.groupby("group", sort=False)[["experiment", "condition"]].transform("nunique")
    return (counts <= 1).all(axis=1)


SAMPLES_SCHEMA = pa.DataFrameSchema(
    {
        "experiment": _column(str, _isin(EXPERIMENTS)),
        "condition": _column(str, _isin(CONDITIONS)),
        "group": _column(str, _ID),
        "trial": _column(str, _isin(MOTION_CHARACTERS)),
        "agent": _column(str, _isin(AGENTS)),
        "t": _column(
            float,
            pa.Check.in_range(
                0, MAX_TRIAL_S, error=f"seconds from the trial start, 0-{MAX_TRIAL_S:g} (ms?)"
            ),
        ),
        "wrist_x": _column(float, _metres(_HALF_X, "x"), nullable=True),
        "wrist_y": _column(float, _metres(_HALF_Y, "y"), nullable=True),
        "wrist_z": _column(float, _metres(_TOP_Z, "z"), nullable=True),
    },
    checks=[
        pa.Check(_increasing_time, error="t strictly increasing within group, trial and agent"),
        pa.Check(_one_condition_per_group, error="one experiment and condition per group"),
    ],
    strict=True,
    ordered=False,
)

BLOCKS_SCHEMA = pa.DataFrameSchema(
    {
        "group": _column(str, _ID),
        "trial": _column(str, _isin(MOTION_CHARACTERS)),
        "block_id": _column(int, _isin(BLOCK_IDS)),
        "colour": _column(str, _isin(sorted(set(COLOUR_OF_BLOCK.values())))),
        "x": _column(float, _metres(_HALF_X, "x")),
        "y": _column(float, _metres(_HALF_Y, "y")),
    },
    checks=[
        pa.Check(
            lambda df: df["colour"] == df["block_id"].map(COLOUR_OF_BLOCK),
            error="the block's colour in the task: "
            + ", ".join(f"{b} {c}" for b, c in COLOUR_OF_BLOCK.items()),
        )
    ],
    unique=["group", "trial", "block_id"],
    strict=True,
    ordered=False,
)

PICKS_SCHEMA = pa.DataFrameSchema(
    {
        "group": _column(str, _ID),
        "trial": _column(str, _isin(MOTION_CHARACTERS)),
        "agent": _column(str, _isin(AGENTS)),
        "block_id": _column(int, _isin(BLOCK_IDS)),
        "t_grasp": _column(float, pa.Check.in_range(0, MAX_TRIAL_S, error="seconds, 0-600")),
        "t_place": _column(float, pa.Check.in_range(0, MAX_TRIAL_S, error="seconds, 0-600")),
        "segment": _column(str, _isin("abcdefg")),
    },
    checks=[
        pa.Check(lambda df: df["t_place"] > df["t_grasp"], error="t_place after t_grasp"),
        pa.Check(
            lambda df: pd.Series(
                [
                    s in SEGMENTS_OF_CHARACTER.get(c, "")
                    for c, s in zip(df["trial"], df["segment"], strict=True)
                ],
                index=df.index,
            ),
            error="a segment of the trial's character: "
            + ", ".join(f"{c} {s}" for c, s in SEGMENTS_OF_CHARACTER.items()),
        ),
        pa.Check(
            lambda df: ~df.duplicated(["group", "trial", "segment"], keep=False),
            error="each segment filled once per trial",
        ),
    ],
    unique=["group", "trial", "block_id"],
    strict=True,
    ordered=False,
)

PARTICIPANTS_SCHEMA = pa.DataFrameSchema(
    {
        "id": _column(str, _ID),
        "group": _column(str, _ID),
        "role": _column(str, _isin(AGENTS)),
        "handedness": _column(str, _isin(HANDEDNESS)),
        "gender": _column(str, _isin(GENDERS)),
        "age": _column(int, pa.Check.in_range(10, 100, error="an age in years, 10-100")),
        "height_cm": _column(
            int, pa.Check.in_range(100, 230, error="a height in cm, 100-230 (metres?)")
        ),
    },
    unique=["group", "role"],
    strict=True,
    ordered=False,
)

SCHEMAS = {
    "samples": SAMPLES_SCHEMA,
    "blocks": BLOCKS_SCHEMA,
    "picks": PICKS_SCHEMA,
    "participants": PARTICIPANTS_SCHEMA,
}
_WIDE = {
    "t strictly increasing": "t",
    "one experiment and condition": "condition",
    "the block's colour": "colour",
    "t_place after t_grasp": "t_place",
    "a segment of the trial's": "segment",
    "each segment filled once": "segment",
}


def read_parquet(path: Path) -> pd.DataFrame:
    """A Parquet file as a frame; a missing, empty or corrupt file is an InputError."""
    path = Path(path)
    if not path.exists():
        raise InputError(f"{path}: file not found")
    if path.stat().st_size == 0:
        raise InputError(f"{path}: file is empty; expected a Parquet table")
    try:
        return pq.read_table(path).to_pandas()
    except (pa_arrow.ArrowInvalid, OSError) as err:
        raise InputError(f"{path}: not a readable Parquet file ({err})") from None


def write_parquet(path: Path | str, frame: pd.DataFrame) -> None:
    """Parquet (zstd) written beside path and renamed into place; same frame, same bytes."""
    with atomic_path(path) as tmp:
        pq.write_table(
            pa_arrow.Table.from_pandas(frame, preserve_index=False), tmp, compression="zstd"
        )


def _missing_keys(
    frame: pd.DataFrame, keys: list[str], reference: pd.DataFrame, ref_keys: list[str]
) -> pd.Index:
    ref = pd.MultiIndex.from_frame(reference[ref_keys].drop_duplicates())
    return frame.index[~pd.MultiIndex.from_frame(frame[keys]).isin(ref)]


def check_consistency(tables: dict[str, pd.DataFrame], paths: dict[str, Path]) -> None:
    """What the four tables say about each other; raise InputError listing every problem."""
    samples, blocks, picks, people = (tables[k] for k in TABLES)
    problems = []

    def report(table: str, rows: pd.Index, column: str, expected: str) -> None:
        if len(rows):
            problems.append(f"{paths[table]}: column {column!r}: {rows_text(rows)}: {expected}")

    agents = people.rename(columns={"role": "agent"})
    report(
        "picks",
        _missing_keys(picks, ["group", "agent"], agents, ["group", "agent"]),
        "agent",
        f"an agent of the group in {paths['participants']}",
    )
    report(
        "samples",
        _missing_keys(samples, ["group", "agent"], agents, ["group", "agent"]),
        "agent",
        f"an agent of the group in {paths['participants']}",
    )
    report(
        "picks",
        _missing_keys(
            picks, ["group", "trial", "block_id"], blocks, ["group", "trial", "block_id"]
        ),
        "block_id",
        f"a block of the trial in {paths['blocks']}",
    )
    report(
        "picks",
        _missing_keys(picks, ["group", "trial"], samples, ["group", "trial"]),
        "trial",
        f"a trial with samples in {paths['samples']}",
    )

    complete = blocks.groupby(["group", "trial"])["block_id"].transform("size") == len(BLOCK_IDS)
    report(
        "blocks",
        blocks.index[~complete],
        "block_id",
        f"all {len(BLOCK_IDS)} blocks {list(BLOCK_IDS)} in each trial",
    )

    span = samples.groupby(["group", "trial"])["t"].agg(["min", "max"])
    timed = picks.join(span, on=["group", "trial"])
    outside = (timed["t_grasp"] < timed["min"]) | (timed["t_place"] > timed["max"])
    report(
        "picks",
        picks.index[outside.fillna(False)],
        "t_grasp",
        "grasp and place within the trial's sample times",
    )

    ordered = picks.sort_values(["group", "trial", "agent", "t_grasp"])
    previous_place = ordered.groupby(["group", "trial", "agent"])["t_place"].shift()
    report(
        "picks",
        ordered.index[ordered["t_grasp"] < previous_place].sort_values(),
        "t_grasp",
        "one block in a hand at a time (a grasp after the agent's previous place)",
    )

    per_trial = picks.groupby(["group", "trial"])["block_id"].transform("size")
    needed = picks["trial"].map(lambda c: len(SEGMENTS_OF_CHARACTER.get(c, "")))
    report(
        "picks",
        picks.index[per_trial != needed],
        "trial",
        "one pick per segment of the character (H 5, 9 6, 8 7, ...)",
    )
    if problems:
        raise InputError("\n".join(problems))


def check_sampling_rate(samples: pd.DataFrame, path: Path, rate_hz: float) -> None:
    """Each track's median sample step is 1/rate_hz (within 5 %): a log recorded at
    another rate would be downsampled and fitted on the wrong time base (Section 4.1)."""
    keys = ["group", "trial", "agent"]
    step = samples.groupby(keys, sort=False)["t"].diff()
    median = step.groupby([samples[k] for k in keys], sort=False).median()
    off = median[(median - 1 / rate_hz).abs() > 0.05 / rate_hz]
    if not off.empty:
        tracks = ", ".join(f"{g}/{t}/{a}" for g, t, a in off.index[:5])
        more = " ..." if len(off) > 5 else ""
        rows = np.flatnonzero(pd.MultiIndex.from_frame(samples[keys]).isin(off.index))
        raise InputError(
            f"{path}: column 't': {rows_text(rows)}: {len(off)} tracks "
            f"({tracks}{more}) are sampled every "
            f"{off.iloc[0] * 1000:.3g} ms; expected {1000 / rate_hz:g} ms "
            f"(config motion.rate_hz {rate_hz:g}): resample the logs or set the rate"
        )


def log_paths(directory: Path | str) -> dict[str, Path]:
    """The four tables' files in one experiment's log directory."""
    return {name: Path(directory) / f"{name}.parquet" for name in TABLES}


def read_motion_logs(paths: dict[str, Path]) -> dict[str, pd.DataFrame]:
    """The four tables of one experiment, each checked, then checked against each other."""
    paths = {k: Path(paths[k]) for k in TABLES}
    tables, problems = {}, []
    for name in TABLES:
        try:
            frame = read_parquet(paths[name]).reset_index(drop=True)
            tables[name] = validate(paths[name], frame, SCHEMAS[name], _WIDE)
        except InputError as err:
            problems.append(str(err))
    if problems:
        raise InputError("\n".join(problems))
    check_consistency(tables, paths)
    return tables


def read_validated_logs(directory: Path | str) -> dict[str, pd.DataFrame]:
    """The four typed copies the validation step wrote (`validate-motion`), unchecked: every
    consumer of motion logs reads these, never the raw files."""
    return {name: pq.read_table(path).to_pandas() for name, path in log_paths(directory).items()}


def finite_wrist(samples: pd.DataFrame) -> np.ndarray:
    """Rows whose three wrist coordinates are all tracked."""
    return samples[["wrist_x", "wrist_y", "wrist_z"]].notna().all(axis=1).to_numpy()
