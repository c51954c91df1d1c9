"""Importing other labs' motion capture (C3D, Vicon marker CSV, OptiTrack Motive CSV) into
the samples table: units, frame and rate converted, lost frames kept lost, and bad files
named."""

import subprocess
import sys
import warnings

import numpy as np
import pandas as pd
import pytest

from pipeline.errors import InputError
from pipeline.ingest.mocap import (
    TableFrame,
    Track,
    read_c3d,
    read_motive_csv,
    read_vicon_csv,
    resample,
)
from pipeline.ingest.motion import SAMPLES_SCHEMA
from pipeline.ingest.validation import validate

RATE = 200.0
FRAMES = 41  # 0.2 s at 200 Hz
LOST = 10  # a frame the cameras lost


def _path_mm(k: np.ndarray) -> np.ndarray:
    """A wrist moving 1 mm per frame along the lab's x axis, 10 cm above the table."""
    return np.column_stack([100.0 + k, -150.0 + 0 * k, 100.0 + 0 * k])


def _write_c3d(path, units="mm  ", per_point=None):
    """RWRA on _path_mm and LWRA at the origin; `per_point` writes POINT:UNITS as a 4 x 2
    character array, one entry per point, as Optotrak's exports do."""
    import c3d

    writer = c3d.Writer(point_rate=RATE, point_units=units)
    if per_point is not None:
        cells = "".join(u.ljust(4) for u in per_point)
        writer.point_group.add_str("UNITS", "units per point", cells, 4, len(per_point))
    writer.set_point_labels(["RWRA", "LWRA"])
    frames = []
    for k, xyz in enumerate(_path_mm(np.arange(FRAMES))):
        points = np.zeros((2, 5), dtype=np.float32)
        points[0, :3], points[0, 3] = xyz, (-1.0 if k == LOST else 0.5)
        points[1, :3], points[1, 3] = (0.0, 0.0, 0.0), 0.5
        frames.append((points, np.zeros((0, 0), dtype=np.float32)))
    writer.add_frames(frames)
    with path.open("wb") as handle, warnings.catch_warnings():
        warnings.filterwarnings("ignore", "No analog data", UserWarning)  # markers only
        writer.write(handle)


def _write_vicon(path, units="mm"):
    lines = ["Trajectories", f"{RATE:g}", ",,P1:LWRA,,,P1:RWRA,,", "Frame,Sub Frame,X,Y,Z,X,Y,Z"]
    lines.append(f",,{units},{units},{units},{units},{units},{units}")
    for k, (x, y, z) in enumerate(_path_mm(np.arange(FRAMES))):
        wrist = ",,," if k == LOST else f"{x:g},{y:g},{z:g}"
        lines.append(f"{k + 1},0,0,0,0,{wrist}")
    path.write_text("\n".join(lines) + "\n")


SKIPPED = 25  # a frame a Motive export left out (its row is missing)


def _write_motive(path, units="Millimeters", rate=RATE, start_frame=1000):
    """Motive 1.23's layout (a rigid body, then two subjects' RWRA markers), Y-up: the lab's
    height is the file's Y and the file's Z points toward the viewer (-y in a Z-up frame)."""
    header = (
        f"Format Version,1.23,Take Name,trial,Take Notes,,Capture Frame Rate,{rate:f},"
        f"Export Frame Rate,{rate:f},Capture Start Time,2024-01-01 10.00.00.000 AM,"
        f"Total Frames in Take,{FRAMES},Total Exported Frames,{FRAMES},Rotation Type,"
        f"Quaternion,Length Units,{units},Coordinate Space,Global"
    )
    lines = [
        header,
        "",
        ",Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,"
        "Marker,Marker,Marker,Marker,Marker,Marker",
        ",Name,Table,Table,Table,Table,Table,Table,Table,P1:RWRA,P1:RWRA,P1:RWRA,P2:RWRA,"
        "P2:RWRA,P2:RWRA",
        ",ID,1,1,1,1,1,1,1,2,2,2,3,3,3",
        ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position,Position,Position,"
        "Position,Position,Position,Position",
        "Frame,Time (Seconds),X,Y,Z,W,X,Y,Z,X,Y,Z,X,Y,Z",
    ]
    for k, (x, y, z) in enumerate(_path_mm(np.arange(FRAMES))):
        if k == SKIPPED:
            continue
        wrist = ",," if k == LOST else f"{x:g},{z:g},{-y:g}"  # Z-up (x, y, z) -> Y-up (x, z, -y)
        frame = start_frame + k
        lines.append(f"{frame},{frame / rate:.6f},0,0,0,1,0,0,0,{wrist},{x + 1000:g},{z:g},{-y:g}")
    path.write_text("\n".join(lines) + "\n")


WRITERS = {"c3d": _write_c3d, "vicon_csv": _write_vicon, "motive_csv": _write_motive}
READERS = {"c3d": read_c3d, "vicon_csv": read_vicon_csv, "motive_csv": read_motive_csv}


@pytest.mark.parametrize("kind", WRITERS)
def test_a_track_is_read_in_metres_with_the_lost_frame_lost(tmp_path, kind):
    path = tmp_path / f"trial.{kind}"
    WRITERS[kind](path)
    track = READERS[kind](path, "P1:RWRA" if kind == "motive_csv" else "RWRA")
    assert track.rate_hz == RATE and track.xyz.shape == (FRAMES, 3)
    expected = _path_mm(np.arange(FRAMES)) / 1000
    kept = np.arange(FRAMES) != LOST
    if kind == "motive_csv":  # its export also left a frame out
        kept[SKIPPED] = False
        assert np.isnan(track.xyz[SKIPPED]).all()
    np.testing.assert_allclose(track.xyz[kept], expected[kept], atol=1e-7)
    assert np.isnan(track.xyz[LOST]).all()


def test_a_c3d_file_with_units_per_point_scales_each_point_by_its_own(tmp_path):
    _write_c3d(tmp_path / "mm.c3d", per_point=["mm", "cm"])
    _write_c3d(tmp_path / "cm.c3d", per_point=["cm", "mm"])
    in_mm = read_c3d(tmp_path / "mm.c3d", "RWRA").xyz
    in_cm = read_c3d(tmp_path / "cm.c3d", "RWRA").xyz
    kept = np.arange(FRAMES) != LOST
    np.testing.assert_allclose(in_mm[kept], _path_mm(np.arange(FRAMES))[kept] / 1000, atol=1e-7)
    np.testing.assert_allclose(in_cm[kept], 10 * in_mm[kept], rtol=1e-6)
    _write_c3d(tmp_path / "inch.c3d", per_point=["mm", "in"])
    with pytest.raises(
        InputError, match=r"inch\.c3d: POINT:UNITS entry 2 \(LWRA\) says the units are 'in'"
    ):
        read_c3d(tmp_path / "inch.c3d", "LWRA")
    _write_c3d(tmp_path / "three.c3d", per_point=["mm", "mm", "mm"])
    with pytest.raises(InputError, match=r"three\.c3d: POINT:UNITS has 3 entries for 2 points"):
        read_c3d(tmp_path / "three.c3d", "RWRA")


def test_a_motive_export_is_turned_z_up_and_its_subjects_told_apart(tmp_path):
    _write_motive(tmp_path / "dyad.csv", units="Meters", start_frame=0)
    one = read_motive_csv(tmp_path / "dyad.csv", "P1:RWRA").xyz
    two = read_motive_csv(tmp_path / "dyad.csv", "P2:RWRA").xyz
    np.testing.assert_allclose(two[0], [1100.0, -150.0, 100.0])  # metres as written: Z is up
    np.testing.assert_allclose(np.delete(two - one, [LOST, SKIPPED], axis=0)[:, 0], 1000.0)
    with pytest.raises(InputError, match=r"marker 'RWRA' is on several subjects"):
        read_motive_csv(tmp_path / "dyad.csv", "RWRA")
    # a rigid body's position is a track too; its rotation columns are not
    np.testing.assert_allclose(read_motive_csv(tmp_path / "dyad.csv", "Table").xyz[0], 0.0)
    with pytest.raises(InputError, match=r"no marker 'W'; the file has Table, P1:RWRA, P2:RWRA"):
        read_motive_csv(tmp_path / "dyad.csv", "W")


def test_a_motive_export_at_a_lower_rate_keeps_its_frames_in_order(tmp_path):
    """Frame numbers count the capture's frames; the rows' times place them at the export
    rate, so an export at half the capture rate has no gaps between its rows."""
    path = tmp_path / "half.csv"
    _write_motive(path, rate=RATE)
    text = path.read_text().replace(
        f"Export Frame Rate,{RATE:f}", f"Export Frame Rate,{RATE / 2:f}"
    )
    lines = text.splitlines()
    rows = [ln for ln in lines[7:] if int(ln.split(",")[0]) % 2 == 0]  # every second frame
    path.write_text("\n".join(lines[:7] + rows) + "\n")
    track = read_motive_csv(path, "P1:RWRA")
    assert track.rate_hz == RATE / 2 and len(track.xyz) == (FRAMES + 1) // 2
    assert np.isnan(track.xyz[:, 0]).sum() == 1  # frame 10, the lost one, is an even frame


def test_resampling_halves_the_rate_and_keeps_gaps_as_gaps():
    xyz = np.column_stack([np.arange(9.0), np.zeros(9), np.zeros(9)])
    xyz[3] = np.nan
    t, out = resample(Track(xyz, rate_hz=200.0), rate_hz=100.0)
    np.testing.assert_allclose(t, [0, 0.01, 0.02, 0.03, 0.04])
    np.testing.assert_allclose(out[:, 0], [0, 2, 4, 6, 8])  # frames 0, 2, 4, 6, 8 exactly
    t, out = resample(Track(xyz, rate_hz=200.0), rate_hz=300.0)
    assert np.isclose(out[1, 0], 2 / 3)  # between frames 0 and 1, linear
    lost = (t > 0.01) & (t < 0.02)  # between frame 2, 3 (lost) and 4
    assert np.isnan(out[lost]).all() and not np.isnan(out[~lost & (t <= 0.04)]).any()


def test_the_table_frame_moves_the_origin_and_turns_the_axes():
    frame = TableFrame(origin_m=(1.0, 2.0, 0.5), yaw_deg=90.0)
    # the table's x axis points along the lab's y axis: one metre along lab y is table x = 1
    np.testing.assert_allclose(
        frame.apply(np.array([[1.0, 3.0, 0.6]])), [[1.0, 0.0, 0.1]], atol=1e-12
    )


def test_the_command_writes_a_valid_samples_table(tmp_path):
    _write_c3d(tmp_path / "a.c3d")
    _write_vicon(tmp_path / "b.csv")
    _write_motive(tmp_path / "c.csv")
    manifest = tmp_path / "trials.csv"
    manifest.write_text(
        "file,format,marker,experiment,condition,group,trial,agent\n"
        "a.c3d,c3d,RWRA,individual,distance,I01,H,p1\n"
        "b.csv,vicon_csv,RWRA,individual,distance,I01,E,p1\n"
        "c.csv,motive_csv,P1:RWRA,individual,distance,I01,3,p1\n"
    )
    out = tmp_path / "samples.parquet"
    run = subprocess.run(
        [sys.executable, "-m", "pipeline", "import-mocap", "--manifest", str(manifest),
         "--origin", "0.1", "-0.15", "0", "--rate", "100", "--out", str(out)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    samples = pd.read_parquet(out)
    validate(out, samples, SAMPLES_SCHEMA)
    assert samples.groupby("trial").size().to_dict() == {"3": 21, "E": 21, "H": 21}  # 0.2 s
    first = samples[samples.trial == "H"].iloc[1]  # t = 0.01 s: frame 2, 2 mm along x
    assert first.t == pytest.approx(0.01) and first.wrist_x == pytest.approx(0.002, abs=1e-7)
    assert first.wrist_y == pytest.approx(0.0, abs=1e-7)
    # the lost frame, once per trial (Motive's skipped frame 25 falls between samples)
    assert samples.wrist_x.isna().sum() == 3


def test_bad_files_are_named_with_what_was_expected(tmp_path):
    _write_c3d(tmp_path / "a.c3d")
    with pytest.raises(InputError, match=r"a\.c3d: no marker 'RFIN'; the file has RWRA, LWRA"):
        read_c3d(tmp_path / "a.c3d", "RFIN")
    _write_c3d(tmp_path / "inch.c3d", units="in  ")
    with pytest.raises(InputError, match=r"inch\.c3d: POINT:UNITS says the units are 'in'"):
        read_c3d(tmp_path / "inch.c3d", "RWRA")
    (tmp_path / "broken.c3d").write_bytes(b"not a c3d file")
    with pytest.raises(InputError, match=r"broken\.c3d: not a readable C3D file"):
        read_c3d(tmp_path / "broken.c3d", "RWRA")
    _write_vicon(tmp_path / "b.csv", units="ft")
    with pytest.raises(InputError, match=r"b\.csv: line 5, column 6 says the units are 'ft'"):
        read_vicon_csv(tmp_path / "b.csv", "RWRA")
    (tmp_path / "other.csv").write_text("Frame,X\n1,2\n")
    with pytest.raises(InputError, match=r"other\.csv: line 1 .*'Trajectories' export"):
        read_vicon_csv(tmp_path / "other.csv", "RWRA")
    with pytest.raises(InputError, match=r"other\.csv: line 1 .*OptiTrack Motive CSV export"):
        read_motive_csv(tmp_path / "other.csv", "RWRA")
    _write_motive(tmp_path / "inch.csv", units="Inches")
    with pytest.raises(InputError, match=r"inch\.csv: line 1 says the Length Units are 'Inches'"):
        read_motive_csv(tmp_path / "inch.csv", "P1:RWRA")
    _write_motive(tmp_path / "twice.csv")
    lines = (tmp_path / "twice.csv").read_text().splitlines()
    (tmp_path / "twice.csv").write_text("\n".join(lines[:9] + lines[8:]) + "\n")  # a row again
    with pytest.raises(InputError, match=r"twice\.csv: line 10: time .* not after the line before"):
        read_motive_csv(tmp_path / "twice.csv", "P1:RWRA")


def _write_dyad_vicon(path):
    """Two subjects whose right wrists share the marker name RWRA, P2 1 m further along x."""
    lines = ["Trajectories", f"{RATE:g}", ",,P1:RWRA,,,P2:RWRA,,", "Frame,Sub Frame,X,Y,Z,X,Y,Z"]
    lines.append(",,mm,mm,mm,mm,mm,mm")
    for k, (x, y, z) in enumerate(_path_mm(np.arange(FRAMES))):
        lines.append(f"{k + 1},0,{x:g},{y:g},{z:g},{x + 1000:g},{y:g},{z:g}")
    path.write_text("\n".join(lines) + "\n")


def test_a_subject_marker_request_picks_that_subjects_track(tmp_path):
    _write_dyad_vicon(tmp_path / "dyad.csv")
    one = read_vicon_csv(tmp_path / "dyad.csv", "P1:RWRA").xyz
    two = read_vicon_csv(tmp_path / "dyad.csv", "P2:RWRA").xyz
    np.testing.assert_allclose(two[:, 0] - one[:, 0], 1.0)  # metres
    with pytest.raises(InputError, match=r"no marker 'P3:RWRA'; the file has P1:RWRA, P2:RWRA"):
        read_vicon_csv(tmp_path / "dyad.csv", "P3:RWRA")


def test_a_marker_name_two_subjects_share_is_refused_not_guessed(tmp_path):
    _write_dyad_vicon(tmp_path / "dyad.csv")
    with pytest.raises(
        InputError, match=r"marker 'RWRA' is on several subjects \(P1:RWRA, P2:RWRA\); name one"
    ):
        read_vicon_csv(tmp_path / "dyad.csv", "RWRA")
    # one subject with the name: the bare name is enough
    _write_vicon(tmp_path / "one.csv")
    assert read_vicon_csv(tmp_path / "one.csv", "RWRA").xyz.shape == (FRAMES, 3)
