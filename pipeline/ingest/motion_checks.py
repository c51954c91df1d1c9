"""Cross-checks of one experiment's motion logs that catch a swapped or empty input before
anything uses it: the logs' own `experiment` against the slot they were given in, each
listed participant against the samples and picks, and how much of each wrist track the
capture lost. Each table passes its schema first (`pipeline.ingest.motion`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.errors import InputError
from pipeline.ingest.motion import finite_wrist
from pipeline.ingest.validation import rows_text

TRACK = ["group", "trial", "agent"]
WRIST = ["wrist_x", "wrist_y", "wrist_z"]


@dataclass(frozen=True)
class LostLimits:
    """Shares of a track's samples without a wrist position (config motion.lost_share):
    above `warn` the validation record and the report name the track; above `reject` the
    logs are refused, because a field fed a wrist that is mostly missing predicts nothing."""

    warn: float = 0.1
    reject: float = 0.5


def check_experiment(samples: pd.DataFrame, path: Path, experiment: str) -> None:
    """Every sample says the experiment whose slot (input.motion.<experiment>) it came in."""
    wrong = samples.index[samples["experiment"] != experiment]
    if len(wrong):
        said = ", ".join(sorted(samples.loc[wrong, "experiment"].unique()))
        raise InputError(
            f"{path}: column 'experiment': {rows_text(wrong)}: expected {experiment!r}, the "
            f"experiment these logs were given as (input.motion.{experiment}), found {said}: "
            "are the two experiments' logs swapped?"
        )


def check_participants(tables: Mapping[str, pd.DataFrame], paths: Mapping[str, Path]) -> None:
    """Every listed participant has a tracked wrist sample and at least one pick: one without
    them would be counted in the demographics and fitted on nothing."""
    people, samples, picks = tables["participants"], tables["samples"], tables["picks"]
    tracked = samples[finite_wrist(samples)]
    keys = pd.MultiIndex.from_frame(people[["group", "role"]])
    problems = []
    for what, table, frame in (
        ("a tracked wrist sample", "samples", tracked),
        ("a pick", "picks", picks),
    ):
        has = keys.isin(pd.MultiIndex.from_frame(frame[["group", "agent"]].drop_duplicates()))
        if not has.all():
            ids = ", ".join(people.loc[~has, "id"].head(10))
            problems.append(
                f"{paths['participants']}: column 'id': {rows_text(people.index[~has])}: "
                f"participants without {what} in {paths[table]} ({ids}): remove them or add "
                "their logs"
            )
    if problems:
        raise InputError("\n".join(problems))


def lost_shares(samples: pd.DataFrame) -> pd.Series:
    """Per track (group, trial, agent): the share of its samples without a wrist position."""
    lost = pd.Series(~finite_wrist(samples), index=samples.index)
    return lost.groupby([samples[k] for k in TRACK], sort=True).mean()


def _tracks(shares: pd.Series) -> str:
    worst = shares.sort_values(ascending=False, kind="stable")
    shown = ", ".join(f"{g}/{t}/{a} {s:.0%}" for (g, t, a), s in worst.head(5).items())
    return shown + (" ..." if len(worst) > 5 else "")


def check_lost_tracks(samples: pd.DataFrame, path: Path, limits: LostLimits) -> list[str]:
    """Refuse tracks lost for more than `limits.reject` of their samples; return a warning
    naming those lost for more than `limits.warn` (an empty list when none is)."""
    shares = lost_shares(samples)
    refused = shares[shares > limits.reject]
    if len(refused):
        rows = np.flatnonzero(pd.MultiIndex.from_frame(samples[TRACK]).isin(refused.index))
        raise InputError(
            f"{path}: columns {', '.join(WRIST)}: {rows_text(rows)}: {len(refused)} wrist "
            f"tracks are lost for more than {limits.reject:.0%} of their samples "
            f"({_tracks(refused)}); expected at most that (config motion.lost_share.reject): "
            "fill the gaps or leave those trials out"
        )
    warned = shares[shares > limits.warn]
    if not len(warned):
        return []
    return [
        f"{len(warned)} of {len(shares)} wrist tracks lost for more than {limits.warn:.0%} of "
        f"their samples ({_tracks(warned)})"
    ]
