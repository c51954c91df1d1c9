"""The command line: every command is dispatched to the module that defines it."""

import argparse
import importlib
import os
import subprocess
import sys

import pytest

from pipeline.cli.main import COMMANDS, main, parser
from tests.conftest import ROOT


def _commands_of(module: str) -> set[str]:
    sub = argparse.ArgumentParser().add_subparsers()
    importlib.import_module(f"pipeline.cli.{module}").add_commands(sub)
    return set(sub.choices)


def test_the_dispatch_table_names_each_command_of_each_module():
    for module in set(COMMANDS.values()):
        assert _commands_of(module) == {c for c, m in COMMANDS.items() if m == module}


def test_help_lists_every_command(capsys):
    with pytest.raises(SystemExit):
        parser().parse_args(["--help"])
    out = capsys.readouterr().out
    assert all(command in out for command in COMMANDS)


def test_a_step_reports_bad_input_as_one_error_line(tmp_path, capsys):
    code = main(["check-config", str(tmp_path / "missing.yaml")])
    assert code == 1
    assert capsys.readouterr().err.startswith("error: ")


def test_a_reader_that_goes_away_ends_the_command_without_a_traceback(tmp_path):
    """`python -m pipeline summary | head`: the pipe's reader closed before the output."""
    read, write = os.pipe()
    os.close(read)
    with os.fdopen(write, "w") as closed_pipe:
        result = subprocess.run(
            [sys.executable, "-m", "pipeline", "summary", "--reports", str(tmp_path)],
            cwd=ROOT,
            stdout=closed_pipe,
            stderr=subprocess.PIPE,
            text=True,
            timeout=120,
        )
    assert result.returncode == 1
    assert "Traceback" not in result.stderr and "BrokenPipeError" not in result.stderr
