"""The step that validates a run's HRC inputs once, before any other job reads them: every
check, then the typed copies every downstream job reads and the record of what was read
(the motion logs' step is in ``pipeline.cli.validate_motion``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.errors import InputError
from pipeline.ingest.hrc import SCHEMAS as HRC_SCHEMAS
from pipeline.ingest.hrc import read_validated
from pipeline.ingest.hrc_design import check_hrc_design
from pipeline.ingest.sources import DATA_KINDS, source_record, write_typed_copies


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
    write_typed_copies(Path(args.out_dir), tables, records)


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
