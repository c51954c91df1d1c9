"""The `hrc-pipeline` entry point: every step's subcommand (`python -m pipeline` too)."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from pipeline.errors import InputError

# The module of pipeline.cli that holds each command. A step imports only its own module
# (a job starts in a second, not after importing every library the pipeline uses);
# `--help` imports them all.
COMMANDS = {
    "synthesise-hrc": "synthesise_hrc",
    "synthesise-interviews": "synthesise_interviews",
    "synthesise-motion": "synthesise_motion",
    "validate-hrc": "validate",
    "validate-motion": "validate_motion",
    "measures": "measure",
    "motion-fit-input": "motion_fit_input",
    "dyad-interaction": "dyad_interaction",
    "fit-policy": "fit_policy",
    "score-colour": "score_colour",
    "ship-fits": "reference",
    "fit-negotiation": "fit_negotiation",
    "pin-start": "pin_start",
    "recover": "recovery",
    "recovery-exhibits": "recovery_exhibits",
    "calibrate-pace": "closed_loop_pace",
    "simulate-sessions": "closed_loop_sessions",
    "closed-loop-input": "closed_loop_input",
    "closed-loop-exhibits": "closed_loop_exhibits",
    "closed-loop-power": "closed_loop_power",
    "rope-sensitivity": "rope_sensitivity",
    "ann-search": "ann",
    "fit-ann": "ann",
    "ann-tables": "ann_tables",
    "chapter4-tables": "chapter4_tables",
    "reference-tables": "reference_tables",
    "chapter4-figures": "chapter4_figures",
    "motion-summary": "motion_summary",
    "motion-figure": "motion_figure",
    "import-mocap": "mocap",
    "table": "table",
    "figure": "figure",
    "ledger": "ledger",
    "report": "report",
    "summary": "report",
    "check-report": "report",
    "check-browser": "check_browser",
    "manifest": "tools",
    "check-config": "tools",
    "exhibits": "tools",
}


def parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of every command, or of one command's module only."""
    top = argparse.ArgumentParser(
        prog="hrc-pipeline",
        description="Steps of the thesis reproduction pipeline. Normally run through "
        "Snakemake (see README: `make reproduce`); each step can also be run alone.",
    )
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    modules = [COMMANDS[command]] if command in COMMANDS else dict.fromkeys(COMMANDS.values())
    for name in modules:
        importlib.import_module(f"pipeline.cli.{name}").add_commands(sub)
    return top


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parser(argv[0] if argv else None).parse_args(argv)
    try:
        args.func(args)
        sys.stdout.flush()  # inside the try: a closed pipe is found here, not at exit
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (`python -m pipeline summary | head`): end quietly, as the
        # Python docs advise, instead of a traceback at exit
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
