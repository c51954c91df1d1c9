"""Wrist tracks from other labs' motion capture into the motion logs' samples table.

Three sources: C3D files (read with the maintained ``c3d`` package), the marker CSV that
Vicon Nexus exports ("Trajectories": a rate line, a marker-name line, a Frame/Sub Frame/X/Y/Z
line and a units line) and the CSV that OptiTrack Motive exports (a key-value line with the
export frame rate and the length units, then Type, Name, ID, kind and Frame/Time/X/Y/Z lines).
Each trial's wrist marker is converted to the project's conventions
(docs/real_data.md, "Motion logs"): metres from the file's declared units, the table frame
(origin at the table centre, x along the table) from the lab frame by an origin and a
rotation about the vertical, seconds from the first frame, and the sampling rate the
pipeline expects (``motion.rate_hz``) by resampling. Frames where the marker was lost stay NaN.
"""

from __future__ import annotations

import csv
import io
import struct
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.errors import InputError
from pipeline.ingest.encoding import read_text

UNITS_IN_METRES = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}
MANIFEST_COLUMNS = (
    "file",
    "format",
    "marker",
    "experiment",
    "condition",
    "group",
    "trial",
    "agent",
)
FORMATS = ("c3d", "vicon_csv", "motive_csv")
MOTIVE_UNITS = {"meters": 1.0, "centimeters": 1e-2, "millimeters": 1e-3}
MOTIVE_POINTS = {"Marker", "Rigid Body", "Rigid Body Marker", "Bone", "Bone Marker"}


@dataclass(frozen=True)
class Track:
    """One marker's positions (metres, lab frame; NaN where lost) at frames 0..n-1."""

    xyz: np.ndarray
    rate_hz: float


@dataclass(frozen=True)
class TableFrame:
    """Lab frame -> table frame: subtract the table centre (metres, lab frame), then rotate
    by -yaw_deg about the vertical so that the table's x axis becomes x."""

    origin_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    yaw_deg: float = 0.0

    def apply(self, xyz: np.ndarray) -> np.ndarray:
        angle = np.deg2rad(self.yaw_deg)
        c, s = np.cos(angle), np.sin(angle)
        rotation = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
        return (xyz - np.asarray(self.origin_m)) @ rotation.T


def _metres_per_unit(units: str, path: Path, where: str) -> float:
    key = units.strip().lower()
    if key not in UNITS_IN_METRES:
        raise InputError(
            f"{path}: {where} says the units are {units.strip()!r}; "
            f"expected one of {', '.join(UNITS_IN_METRES)}"
        )
    return UNITS_IN_METRES[key]


def _marker_index(labels: list[str], marker: str, path: Path) -> int:
    """The column of `marker`: a "Subject:Marker" label as written, or a bare marker name
    when one subject alone has it (in a dyad both wrists may carry the same name, and
    taking the first would import the other person's hand)."""
    full = [label.strip() for label in labels]
    if ":" in marker:
        if marker in full:
            return full.index(marker)
        present = ", ".join(f for f in full if f)
        raise InputError(f"{path}: no marker {marker!r}; the file has {present}")
    names = [label.split(":")[-1] for label in full]
    hits = [k for k, name in enumerate(names) if name == marker]
    if not hits:
        raise InputError(
            f"{path}: no marker {marker!r}; the file has {', '.join(f for f in full if f)}"
        )
    if len(hits) > 1:
        shared = ", ".join(full[k] for k in hits)
        raise InputError(
            f"{path}: marker {marker!r} is on several subjects ({shared}); name one as "
            "Subject:Marker"
        )
    return hits[0]


def _c3d_point_units(param, k: int, labels: list[str], path: Path) -> tuple[str, str]:
    """Point `k`'s units and where the file says them. POINT:UNITS is one string for all
    points, or (as Optotrak's exports write it) a 2-D character array with one entry per
    point, which the c3d package reads as an array of strings."""
    if param is None:
        raise InputError(f"{path}: no POINT:UNITS parameter; expected the units of the points")
    if len(param.dimensions) < 2:
        return param.string_value, "POINT:UNITS"
    entries = [str(u) for u in np.ravel(param.string_array)]
    if len(entries) != len(labels):
        raise InputError(
            f"{path}: POINT:UNITS has {len(entries)} entries for {len(labels)} points; "
            "expected one string for all points or one per point"
        )
    return entries[k], f"POINT:UNITS entry {k + 1} ({labels[k].strip()})"


def read_c3d(path: Path | str, marker: str) -> Track:
    """A C3D file's `marker` track; residual < 0 (the C3D mark of an invalid point) is NaN."""
    import c3d  # imported here: only the importer needs it

    path = Path(path)
    try:
        with path.open("rb") as handle, warnings.catch_warnings():
            warnings.filterwarnings("ignore", "No analog data", UserWarning)  # markers only
            reader = c3d.Reader(handle)
            labels = list(reader.point_labels)
            k = _marker_index(labels, marker, path)
            units, where = _c3d_point_units(reader.get("POINT:UNITS"), k, labels, path)
            frames = [points[k].copy() for _, points, _ in reader.read_frames()]
            rate = float(reader.point_rate)
    except (OSError, ValueError, AttributeError, IndexError, struct.error) as err:
        if isinstance(err, InputError):
            raise
        raise InputError(f"{path}: not a readable C3D file ({err})") from None
    points = np.array(frames, dtype=float).reshape(-1, 5)
    xyz = points[:, :3] * _metres_per_unit(units, path, where)
    xyz[points[:, 3] < 0] = np.nan
    return Track(xyz, rate)


def read_vicon_csv(path: Path | str, marker: str) -> Track:
    """`marker`'s track from a Vicon Nexus "Trajectories" CSV export; empty cells are NaN."""
    path = Path(path)
    try:
        lines = list(csv.reader(read_text(path).splitlines()))
    except OSError as err:
        raise InputError(f"{path}: cannot read ({err})") from None
    if len(lines) < 5 or lines[0][:1] != ["Trajectories"]:
        raise InputError(
            f"{path}: line 1 is {lines[0][:1] if lines else []}; expected a Vicon "
            "'Trajectories' export (rate, marker names, Frame/Sub Frame/X/Y/Z, units)"
        )
    try:
        rate = float(lines[1][0])
    except (IndexError, ValueError):
        raise InputError(f"{path}: line 2 should be the frame rate in Hz") from None
    names, axes, units = lines[2], lines[3], lines[4]
    first = _marker_index(names, marker, path)
    if axes[first : first + 3] != ["X", "Y", "Z"]:
        raise InputError(f"{path}: line 4, columns {first + 1}-{first + 3}: expected X, Y, Z")
    scale = _metres_per_unit(units[first], path, f"line 5, column {first + 1}")
    rows = [r for r in lines[5:] if any(cell.strip() for cell in r)]
    values = np.full((len(rows), 3), np.nan)
    for i, row in enumerate(rows):
        cells = row[first : first + 3]
        try:
            values[i] = [float(c) if c.strip() else np.nan for c in cells + [""] * (3 - len(cells))]
        except ValueError:
            raise InputError(
                f"{path}: line {i + 6}, columns {first + 1}-{first + 3}: {cells} are not numbers"
            ) from None
    return Track(values * scale, rate)


def _motive_header(lines: list[list[str]], path: Path) -> tuple[float, float, dict[str, int]]:
    """(export frame rate, metres per length unit, {"Type"/"Name"/"Frame": line index})."""
    if not lines or lines[0][:1] != ["Format Version"]:
        raise InputError(
            f"{path}: line 1 is {lines[0][:2] if lines else []}; expected an OptiTrack Motive "
            "CSV export (Format Version, ..., Export Frame Rate, ..., Length Units, ...)"
        )
    meta = dict(zip(lines[0][0::2], lines[0][1::2], strict=False))
    try:
        rate = float(meta["Export Frame Rate"])
    except (KeyError, ValueError):
        raise InputError(f"{path}: line 1 has no number after 'Export Frame Rate'") from None
    units = meta.get("Length Units", "")
    if units.strip().lower() not in MOTIVE_UNITS:
        raise InputError(
            f"{path}: line 1 says the Length Units are {units.strip()!r}; "
            f"expected one of {', '.join(u.title() for u in MOTIVE_UNITS)}"
        )
    rows = {}
    for key, test in (
        ("Type", lambda row: row[1:2] == ["Type"]),
        ("Name", lambda row: row[1:2] == ["Name"]),
        ("Frame", lambda row: row[:2] == ["Frame", "Time (Seconds)"]),
    ):
        found = [k for k, row in enumerate(lines[:12]) if test(row)]
        if not found:
            raise InputError(f"{path}: no {key!r} line in the header (its first 12 lines)")
        rows[key] = found[0]
    return rate, MOTIVE_UNITS[units.strip().lower()], rows


def read_motive_csv(path: Path | str, marker: str) -> Track:
    """`marker`'s track (a marker, or a rigid body's or bone's position) from an OptiTrack
    Motive CSV export; empty cells are NaN, and so are frames the export skipped. Motive's
    global frame is Y-up; the track is returned Z-up, (x, y, z) -> (x, -z, y), a rotation
    about x that keeps the frame right-handed, so the table frame's vertical is z as for the
    other formats."""
    path = Path(path)
    try:
        lines = list(csv.reader(read_text(path).splitlines()))
    except OSError as err:
        raise InputError(f"{path}: cannot read ({err})") from None
    rate, scale, at = _motive_header(lines, path)
    types, names, axes = lines[at["Type"]], lines[at["Name"]], lines[at["Frame"]]
    kinds = lines[at["Frame"] - 1]

    def cell(row: list[str], c: int) -> str:
        return row[c] if c < len(row) else ""

    # the X column of every tracked position, the only columns a marker name can pick
    labels = [
        cell(names, c)
        if cell(types, c) in MOTIVE_POINTS and cell(kinds, c) == "Position" and axis == "X"
        else ""
        for c, axis in enumerate(axes)
    ]
    first = _marker_index(labels, marker, path)
    if axes[first : first + 3] != ["X", "Y", "Z"]:
        raise InputError(
            f"{path}: line {at['Frame'] + 1}, columns {first + 1}-{first + 3}: expected X, Y, Z"
        )
    data = [(at["Frame"] + 2 + i, r) for i, r in enumerate(lines[at["Frame"] + 1 :])]
    data = [(line, r) for line, r in data if any(c.strip() for c in r)]
    if not data:
        raise InputError(f"{path}: no frames after line {at['Frame'] + 1}")
    times, values = [], []
    for line, row in data:
        cells = [cell(row, c).strip() for c in range(first, first + 3)]
        try:
            times.append(float(cell(row, 1)))
            values.append([float(c) if c else np.nan for c in cells])
        except ValueError:
            raise InputError(
                f"{path}: line {line}: the time {cell(row, 1)!r} and columns "
                f"{first + 1}-{first + 3} {cells} should be numbers"
            ) from None
    # rows go to their frame of the export rate by their time (frame numbers count the
    # capture's frames, which differ when the export rate is lower)
    position = (np.asarray(times) - times[0]) * rate
    index = np.rint(position).astype(int)
    off_grid = np.abs(position - index) > 0.01
    if off_grid.any() or (np.diff(index) <= 0).any():
        k = int(np.argmax(off_grid)) if off_grid.any() else int(np.argmax(np.diff(index) <= 0)) + 1
        raise InputError(
            f"{path}: line {data[k][0]}: time {times[k]!r} s is off the {rate:g} Hz frame grid "
            f"that starts at {times[0]!r} s (the export frame rate), or not after the line before"
        )
    y_up = np.full((index[-1] + 1, 3), np.nan)
    y_up[index] = values
    return Track(np.column_stack([y_up[:, 0], -y_up[:, 2], y_up[:, 1]]) * scale, rate)


def resample(track: Track, rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, xyz) at rate_hz from t = 0: linear between the two frames around each time, NaN
    when either was lost. Written here because the libraries' interpolators bridge gaps."""
    frames = len(track.xyz)
    duration = (frames - 1) / track.rate_hz
    t = np.arange(int(np.floor(duration * rate_hz + 1e-9)) + 1) / rate_hz
    position = t * track.rate_hz  # in frames: the source is uniformly sampled
    left = np.minimum(np.floor(position + 1e-9).astype(int), frames - 1)
    fraction = position - left
    fraction[np.abs(fraction) < 1e-9] = 0.0
    right = np.minimum(left + 1, frames - 1)
    between = track.xyz[left] + fraction[:, None] * (track.xyz[right] - track.xyz[left])
    return t, np.where(fraction[:, None] == 0, track.xyz[left], between)


READERS = {"c3d": read_c3d, "vicon_csv": read_vicon_csv, "motive_csv": read_motive_csv}


def samples_from_manifest(
    manifest_path: Path | str, frame: TableFrame, rate_hz: float
) -> pd.DataFrame:
    """The samples table of every trial a manifest CSV lists (one row per file: file,
    format, marker, experiment, condition, group, trial, agent; files relative to it)."""
    manifest_path = Path(manifest_path)
    manifest = pd.read_csv(io.StringIO(read_text(manifest_path)), dtype=str, keep_default_na=False)
    missing = [c for c in MANIFEST_COLUMNS if c not in manifest.columns]
    if missing:
        raise InputError(
            f"{manifest_path}: missing column(s) {', '.join(missing)}; "
            f"expected {', '.join(MANIFEST_COLUMNS)}"
        )
    parts = []
    for line, row in enumerate(manifest.itertuples(index=False), start=2):
        if row.format not in READERS:
            raise InputError(
                f"{manifest_path}: line {line}, column format: {row.format!r}; "
                f"expected one of {', '.join(FORMATS)}"
            )
        track = READERS[row.format](manifest_path.parent / row.file, row.marker)
        t, xyz = resample(track, rate_hz)
        xyz = frame.apply(xyz)
        parts.append(
            pd.DataFrame(
                {
                    "experiment": row.experiment,
                    "condition": row.condition,
                    "group": row.group,
                    "trial": row.trial,
                    "agent": row.agent,
                    "t": t,
                    "wrist_x": xyz[:, 0],
                    "wrist_y": xyz[:, 1],
                    "wrist_z": xyz[:, 2],
                }
            )
        )
    return pd.concat(parts, ignore_index=True)
