"""Argument types shared by the command-line steps."""

from __future__ import annotations

import argparse
import json


def json_value(text: str):
    """An argument given as JSON (a config section the rule passes on whole)."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        raise argparse.ArgumentTypeError(f"not valid JSON: {err}") from err
