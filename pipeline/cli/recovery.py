"""Steps of the parameter-recovery experiment: one generating set, then its exhibits."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline.chapter4.recovery import RecoverySettings, recover
from pipeline.cli.arguments import json_value
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.recovery import parameter_table, recovery_figure, recovery_table
from pipeline.exhibits.render import write_table
from pipeline.io import write_text


def _recover(args: argparse.Namespace) -> None:
    settings = RecoverySettings(seed=args.seed, **args.settings)
    record = recover(settings, args.set, Path(args.checkpoint), args.workers)
    write_text(args.out, json.dumps(record, indent=2) + "\n")


def _exhibits(args: argparse.Namespace) -> None:
    records = [json.loads(Path(p).read_text()) for p in args.records]
    records.sort(key=lambda r: r["set"])
    label = f"{args.data_label} (people deciding with known DNF parameters)"
    tables = Path(args.tables_dir)
    write_table("table_recovery", recovery_table(records), label, tables / "table_recovery")
    write_table(
        "table_recovery_parameters",
        parameter_table(records),
        label,
        tables / "table_recovery_parameters",
    )
    save_figure(
        recovery_figure(records), "fig_recovery", label, Path(args.figures_dir) / "fig_recovery"
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("recover", help="parameter recovery: simulate and fit one generating set")
    p.add_argument("--set", type=int, required=True, help="generating set 1, 2, ...")
    p.add_argument("--seed", type=int, required=True, help="the run's seed")
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="JSON: sets, participants, sensory_noise_m, spread, reference, optimiser, "
        "grid_cell_m, train_share, downsample, substeps, bounds (config chapter4.recovery "
        "and the fits')",
    )
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="optimiser state after each generation")
    p.add_argument("--out", required=True, help="output record (JSON)")
    p.set_defaults(func=_recover)

    p = sub.add_parser("recovery-exhibits", help="the recovery table and figure from the sets")
    p.add_argument("--records", nargs="+", required=True, help="the sets' records (JSON)")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_exhibits)
