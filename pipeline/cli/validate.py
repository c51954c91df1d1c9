"""Steps that validate a run's inputs once, before any other job reads them: every check,
then the typed copies every downstream job reads and the record of what was read."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.errors import InputError
from pipeline.ingest.hrc import SCHEMAS as HRC_SCHEMAS
from pipeline.ingest.hrc import read_validated
from pipeline.ingest.hrc_design import check_hrc_design
from pipeline.ingest.motion import check_sampling_rate, log_paths, read_motion_logs, write_parquet
from pipeline.ingest.sources import DATA_KINDS, source_record, write_sources


def _write_copies(out: Path, tables: dict, records: list[dict]) -> None:
    """The typed copies (Parquet) and, last, the record of the inputs they copy."""
    for name, frame in tables.items():
        write_parquet(out / f"{name}.parquet", frame)
    write_sources(out / "sources.json", records)


def _hrc(args: argparse.Namespace) -> None:
    paths = {name: Path(getattr(args, name)) for name in HRC_SCHEMAS}
    kinds = {
        "characters": args.kind,
        "questionnaire": args.kind,
        "interviews": args.interviews_kind,
    }
    tables, problems = {}, []
    for name, schema in HRC_SCHEMAS.items():
        try:
            tables[name] = read_validated(paths[name], schema)
        except InputError as err:
            problems.append(str(err))
    if problems:
        raise InputError("\n".join(problems))
    check_hrc_design(tables, paths, interviews_linked=args.interviews_kind == args.kind)
    records = [source_record(f"HRC {n}", paths[n], kinds[n], len(tables[n])) for n in tables]
    _write_copies(Path(args.out_dir), tables, records)


def _motion(args: argparse.Namespace) -> None:
    paths = log_paths(args.logs)
    tables = read_motion_logs(paths)
    check_sampling_rate(tables["samples"], paths["samples"], args.rate_hz)
    role = f"motion logs ({args.experiment})"
    records = [
        source_record(f"{role}: {n}", paths[n], args.kind, len(t)) for n, t in tables.items()
    ]
    _write_copies(Path(args.out_dir), tables, records)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "validate-hrc", help="check the HRC tables and interviews together; write typed copies"
    )
    p.add_argument("--characters", required=True, help="hrc_characters.csv")
    p.add_argument("--questionnaire", required=True, help="questionnaire_items.csv")
    p.add_argument("--interviews", required=True, help="interviews.csv")
    p.add_argument("--kind", choices=DATA_KINDS, required=True, help="source of the two HRC tables")
    p.add_argument("--interviews-kind", choices=DATA_KINDS, required=True, help="their source")
    p.add_argument("--out-dir", required=True, help="typed copies and sources.json go here")
    p.set_defaults(func=_hrc)

    p = sub.add_parser(
        "validate-motion", help="check one experiment's motion logs; write typed copies"
    )
    p.add_argument("--experiment", required=True, help="individual or dyadic")
    p.add_argument("--logs", required=True, help="directory with the four Parquet tables")
    p.add_argument("--rate-hz", type=float, required=True, help="the logs' sampling rate")
    p.add_argument("--kind", choices=DATA_KINDS, required=True, help="source of the logs")
    p.add_argument("--out-dir", required=True, help="typed copies and sources.json go here")
    p.set_defaults(func=_motion)
