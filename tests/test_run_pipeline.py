"""scripts/run-pipeline: a Snakemake run already working in the directory is left alone, and
config files are checked before Snakemake reads them."""

import os
import shutil
import subprocess
import sys
import time

import pytest

from tests.conftest import ROOT


@pytest.fixture
def project(tmp_path):
    """A directory with the config and a fake Snakemake that records its calls."""
    shutil.copytree(ROOT / "config", tmp_path / "config")
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "python").write_text(f'#!/bin/sh\nexec {sys.executable} "$@"\n')
    (bin_dir / "snakemake").write_text(f'#!/bin/sh\necho "$*" >> {tmp_path}/calls\n')
    for name in ("python", "snakemake"):
        (bin_dir / name).chmod(0o755)
    return tmp_path


def run(project, *args):
    env = os.environ | {
        "SNAKEMAKE_BIN": str(project / "bin" / "snakemake"),
        "PYTHONPATH": str(ROOT),
    }
    return subprocess.run(
        [str(ROOT / "scripts" / "run-pipeline"), "--cores", "1", *args],
        cwd=project,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_a_live_snakemake_keeps_its_lock_and_the_second_run_stops(project):
    live = subprocess.Popen(["bash", "-c", "exec -a snakemake sleep 60"], cwd=project)
    try:
        time.sleep(0.5)
        result = run(project, "-n")
        assert result.returncode == 1
        assert f"a Snakemake process (pid {live.pid}) is running" in result.stderr
        assert not (project / "calls").exists()  # neither --unlock nor a run
    finally:
        live.kill()
        live.wait()
    result = run(project, "-n")
    assert result.returncode == 0, result.stderr
    calls = (project / "calls").read_text().splitlines()
    assert calls[0].startswith("--unlock") and calls[1].startswith("--rerun-incomplete")


def test_a_run_started_from_a_process_that_names_snakemake_is_not_stopped(project):
    """make's shell and kill-and-resume carry SNAKEMAKE_BIN=.../snakemake in their command
    lines; neither they nor a run named so are a live Snakemake to wait for."""
    env = os.environ | {
        "SNAKEMAKE_BIN": str(project / "bin" / "snakemake"),
        "PYTHONPATH": str(ROOT),
    }
    outer = subprocess.run(
        ["bash", "-c", f"exec -a snakemake bash {ROOT / 'scripts' / 'run-pipeline'} --cores 1 -n"],
        cwd=project, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert outer.returncode == 0, outer.stderr
    shell = subprocess.Popen(
        ["sh", "-c", f"sleep 60; echo SNAKEMAKE_BIN={project}/bin/snakemake"], cwd=project
    )
    try:
        time.sleep(0.5)
        assert run(project, "-n").returncode == 0  # a shell naming it is not Snakemake
    finally:
        shell.kill()
        shell.wait()


def test_a_broken_overlay_is_named_before_snakemake_runs(project):
    (project / "overlay.yaml").write_text("seed: 1\nseed: 2\n")
    result = run(project, "-n", "--configfile", "overlay.yaml")
    assert result.returncode == 1
    assert "overlay.yaml: line 2, column 1: key 'seed' given twice" in result.stderr
    assert not (project / "calls").exists()
