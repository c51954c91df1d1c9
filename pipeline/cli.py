"""Command line of the pipeline; the Snakemake rules call these steps one by one.

hrc-pipeline --help
hrc-pipeline table --help
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
import yaml

from pipeline import cli_chapter4, cli_motion, ledger, registry, report
from pipeline import compare as comparison
from pipeline import config as config_module
from pipeline.compare import ALL_ROWS
from pipeline.errors import InputError
from pipeline.hrc_measures import car_trials, participant_measures
from pipeline.hrc_schema import (
    HRC_CHARACTERS_SCHEMA,
    INTERVIEWS_SCHEMA,
    QUESTIONNAIRE_SCHEMA,
    read_validated,
)
from pipeline.io import sha256, write_csv, write_text
from pipeline.render import caption_with_source, figure_title, write_all
from pipeline.synthetic_car import simulate_car
from pipeline.synthetic_hrc import simulate_hrc
from pipeline.synthetic_interviews import simulate_interviews
from pipeline.tables import build


def _synthesise_interviews(args: argparse.Namespace) -> None:
    targets = yaml.safe_load(Path(args.targets).read_text())["interviews"]
    write_csv(
        args.out, simulate_interviews(targets, args.n_participants, args.agreement, args.seed)
    )


def _synthesise_hrc(args: argparse.Namespace) -> None:
    targets = yaml.safe_load(Path(args.targets).read_text())
    characters, questionnaire = simulate_hrc(
        targets, args.n_participants, args.correlation, args.seed
    )
    if "car" in targets:  # Chapter 6, in Table 6.1's orders
        orders = pd.read_csv(targets["car"]["orders"])
        car_characters, car_items = simulate_car(
            targets["car"], orders, args.correlation, args.seed
        )
        characters = pd.concat([characters, car_characters], ignore_index=True)
        questionnaire = pd.concat([questionnaire, car_items], ignore_index=True)
    write_csv(args.characters, characters)
    write_csv(args.questionnaire, questionnaire)


def _measures(args: argparse.Namespace) -> None:
    characters = read_validated(Path(args.characters), HRC_CHARACTERS_SCHEMA)
    questionnaire = read_validated(Path(args.questionnaire), QUESTIONNAIRE_SCHEMA)
    measures = participant_measures(
        characters, questionnaire, Path(args.characters), Path(args.questionnaire)
    )
    write_csv(args.out, measures)
    if args.car_out:
        write_csv(args.car_out, car_trials(characters, questionnaire))


def _calibrated_rows(targets_path: str | None, table: str) -> set[str]:
    """Rows (measures, interview questions) whose numbers in `table` the synthetic cohort
    reproduces by construction: the keys of target entries that name that table."""
    if not targets_path:
        return set()

    def walk(node: dict):
        for key, value in node.items():
            if isinstance(value, dict):
                if value.get("table") == table:
                    yield key
                if table in value.get("whole_tables", ()):
                    yield ALL_ROWS
                yield from walk(value)

    return set(walk(yaml.safe_load(Path(targets_path).read_text())))


def _table(args: argparse.Namespace) -> None:
    entry = registry.entry(args.id)
    if "rule" in entry:
        raise InputError(f"table {args.id} is built by the {entry['rule']} step, not `table`")
    dataset = entry.get("dataset", "measures")
    if getattr(args, dataset) is None:
        raise InputError(f"table {args.id} is built from {dataset}: give --{dataset}")
    if dataset == "interviews":
        data = {"interviews": read_validated(Path(args.interviews), INTERVIEWS_SCHEMA)}
    elif dataset == "characters":
        data = {"characters": read_validated(Path(args.characters), HRC_CHARACTERS_SCHEMA)}
    elif dataset == "car":
        data = {"car": pd.read_csv(args.car)}
    else:
        data = {"measures": pd.read_csv(args.measures)}
    settings = yaml.safe_load(Path(args.config).read_text()) if args.config else {}
    built = build(entry, data, args.alpha, settings)
    caption = caption_with_source(entry["caption"], args.data_label)
    write_all(args.id, caption, built, Path(args.prefix), entry.get("label"))
    reported = comparison.read_reported(args.reported)
    result = comparison.compare(
        reported, entry["reported"], built.values, _calibrated_rows(args.targets, entry["reported"])
    )
    write_csv(args.comparison, result)


def _figure(args: argparse.Namespace) -> None:
    from pipeline import figures  # matplotlib only where figures are drawn

    entry = registry.entry(args.id)
    caption = f"{figure_title(args.id)}: {entry['caption']} Data: {args.data_label}."
    data = args.car if entry.get("dataset") == "car" else args.measures
    if data is None:
        raise InputError(f"figure {args.id} is built from the car trials: give --car")
    figures.render(entry, pd.read_csv(data), caption, Path(args.prefix))


def _ledger(args: argparse.Namespace) -> None:
    reported = comparison.read_reported(args.reported)
    frames = [pd.read_csv(p, dtype={"table": str, "printed": str}) for p in args.comparisons]
    rows = ledger.build(reported, pd.concat(frames, ignore_index=True))
    write_csv(args.csv, rows)
    write_text(args.markdown, ledger.markdown(rows, args.data_label))


def _fingerprint(args: argparse.Namespace) -> None:
    """sha256sum-style lines; by file name only, so the project's location does not matter."""
    names = {Path(p).name if args.names_only else str(p): p for p in args.files}
    lines = [f"{sha256(names[n])}  {n}" for n in sorted(names)]
    write_text(args.out, "\n".join(lines) + "\n")


def _report(args: argparse.Namespace) -> None:
    page = report.build(
        tables_dir=Path(args.tables_dir),
        figures_dir=Path(args.figures_dir),
        comparisons_dir=Path(args.comparisons_dir),
        ledger_csv=Path(args.ledger),
        config=yaml.safe_load(Path(args.config).read_text()),
        inputs=[Path(p) for p in args.inputs],
        data_label=args.data_label,
        synthetic=args.synthetic,
        project=Path(args.project),
        chapter4_tables=[Path(p) for p in args.chapter4_tables],
        chapter4_figures=[Path(p) for p in args.chapter4_figures],
    )
    write_text(args.out, page)


def _check_config(args: argparse.Namespace) -> None:
    config_module.load(args.config)
    print(f"{args.config}: valid")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="hrc-pipeline",
        description="Steps of the thesis reproduction pipeline. Normally run through "
        "Snakemake (see README); each step can also be run alone.",
    )
    sub = top.add_subparsers(dest="command", required=True)

    p = sub.add_parser("synthesise-hrc", help="write the seeded synthetic HRC cohort (Chapter 5)")
    p.add_argument("--targets", required=True, help="calibration targets YAML")
    p.add_argument("--n-participants", type=int, default=40, help="per experiment (default 40)")
    p.add_argument(
        "--correlation",
        type=float,
        default=0.5,
        help="within-subject correlation of the two conditions (default 0.5)",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--characters", required=True, help="output hrc_characters.csv")
    p.add_argument("--questionnaire", required=True, help="output questionnaire_items.csv")
    p.set_defaults(func=_synthesise_hrc)

    p = sub.add_parser("synthesise-interviews", help="write the seeded synthetic interview codes")
    p.add_argument("--targets", required=True, help="calibration targets YAML (interviews key)")
    p.add_argument("--n-participants", type=int, default=40, help="per experiment (default 40)")
    p.add_argument(
        "--agreement",
        type=float,
        default=0.7,
        help="chance a Q3 answer follows the Q2 answer where counts allow (0.7)",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out", required=True, help="output interviews.csv")
    p.set_defaults(func=_synthesise_interviews)

    p = sub.add_parser("measures", help="validate HRC CSVs and compute per-participant measures")
    p.add_argument("--characters", required=True, help="hrc_characters.csv")
    p.add_argument("--questionnaire", required=True, help="questionnaire_items.csv")
    p.add_argument("--out", required=True, help="output participant_measures.csv")
    p.add_argument("--car-out", help="output car_trials.csv (Chapter 6, one row per trial)")
    p.set_defaults(func=_measures)

    p = sub.add_parser("table", help="build one registry table and compare it with the thesis")
    p.add_argument("--id", required=True, help=f"one of: {', '.join(registry.generic_tables())}")
    p.add_argument("--measures", help="participant_measures.csv (tables of measures)")
    p.add_argument("--interviews", help="interviews.csv (tables of interview codes)")
    p.add_argument("--characters", help="hrc_characters.csv (tables of per-character data)")
    p.add_argument("--car", help="car_trials.csv (Chapter 6 tables of per-trial data)")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--alpha", type=float, default=0.05, help="JB significance level")
    p.add_argument("--config", help="the run's resolved config (for tables with a config_section)")
    p.add_argument("--data-label", required=True, help="data source named in the caption")
    p.add_argument("--targets", help="synthetic targets YAML: marks by-construction numbers")
    p.add_argument("--prefix", required=True, help="output stem, e.g. reports/tables/table_5_1")
    p.add_argument("--comparison", required=True, help="output comparison CSV")
    p.set_defaults(func=_table)

    p = sub.add_parser("figure", help="draw one registry figure as PNG and PDF")
    p.add_argument("--id", required=True, help=f"one of: {', '.join(registry.figures())}")
    p.add_argument("--measures", required=True, help="participant_measures.csv")
    p.add_argument("--car", help="car_trials.csv (Chapter 6 figures by trial position)")
    p.add_argument("--data-label", required=True, help="data source named in the caption")
    p.add_argument("--prefix", required=True, help="output stem, e.g. reports/figures/fig_5_2")
    p.set_defaults(func=_figure)

    p = sub.add_parser("ledger", help="the reproduction ledger: derived, data, by-construction")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--comparisons", nargs="+", required=True, help="per-table comparison CSVs")
    p.add_argument("--data-label", required=True)
    p.add_argument("--csv", required=True, help="output reports/ledger.csv")
    p.add_argument("--markdown", required=True, help="output reports/ledger.md")
    p.set_defaults(func=_ledger)

    p = sub.add_parser("fingerprint", help="sha256 of files: code fingerprint, output manifest")
    p.add_argument("files", nargs="+")
    p.add_argument("--out", required=True)
    p.add_argument("--names-only", action="store_true", help="list files by name, not path")
    p.set_defaults(func=_fingerprint)

    p = sub.add_parser("report", help="the HTML report: tables by chapter, ledger, provenance")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.add_argument("--comparisons-dir", required=True)
    p.add_argument("--ledger", required=True, help="reports/ledger.csv")
    p.add_argument("--config", required=True, help="the run's resolved config YAML")
    p.add_argument("--inputs", nargs="+", required=True, help="input files to hash")
    p.add_argument("--data-label", required=True)
    p.add_argument("--synthetic", action="store_true", help="data is the synthetic cohort")
    p.add_argument("--project", default=".", help="project directory (for the git commit)")
    p.add_argument("--chapter4-tables", nargs="*", default=[], help="Chapter 4 tables (.md)")
    p.add_argument("--chapter4-figures", nargs="*", default=[], help="Chapter 4 figures (.png)")
    p.add_argument("--out", required=True, help="output reports/report.html")
    p.set_defaults(func=_report)

    p = sub.add_parser("check-config", help="validate a config file against the schema")
    p.add_argument("config")
    p.set_defaults(func=_check_config)
    cli_motion.add_commands(sub)
    cli_chapter4.add_commands(sub)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
