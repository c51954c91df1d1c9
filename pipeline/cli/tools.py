"""Housekeeping steps: the output manifest and a config check."""

from __future__ import annotations

import argparse

from pipeline import config, registry
from pipeline.io import sha256, write_text


def _manifest(args: argparse.Namespace) -> None:
    """sha256sum-style lines of the given files, sorted by path."""
    lines = [f"{sha256(p)}  {p}" for p in sorted(set(args.files))]
    write_text(args.out, "\n".join(lines) + "\n")


def _check_config(args: argparse.Namespace) -> None:
    config.load(*args.configs)
    print(f"{' + '.join(args.configs)}: valid")


def _exhibits(args: argparse.Namespace) -> None:
    print(registry.markdown_list(), end="")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("manifest", help="SHA-256 of every output (reports/manifest.sha256)")
    p.add_argument("files", nargs="+")
    p.add_argument("--out", required=True)
    p.set_defaults(func=_manifest)

    p = sub.add_parser(
        "check-config",
        help="validate config files (later ones laid over earlier) against the schema",
    )
    p.add_argument("configs", nargs="+", help="e.g. config/config.yaml config/test.yaml")
    p.set_defaults(func=_check_config)

    p = sub.add_parser("exhibits", help="every registry exhibit and its target (docs/exhibits.md)")
    p.set_defaults(func=_exhibits)
