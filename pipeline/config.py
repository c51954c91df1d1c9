"""Load and validate the pipeline config against pipeline/schemas/config.schema.json."""

from __future__ import annotations

import json
from collections.abc import Mapping
from importlib import resources
from pathlib import Path

import jsonschema
import yaml

from pipeline.errors import InputError


def schema() -> dict:
    return json.loads(
        resources.files("pipeline").joinpath("schemas/config.schema.json").read_text()
    )


def validate(config: Mapping, source: str) -> None:
    """Raise InputError naming the key and what was expected, for the first problems found."""
    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(dict(config)), key=lambda e: list(e.absolute_path))
    lines = []
    for err in errors[:5]:
        key = ".".join(str(p) for p in err.absolute_path) or "(top level)"
        expected = err.schema.get("description") or _expected(err)
        lines.append(f"{source}: key {key!r}: {err.message}; expected {expected}")
    if not errors:  # what a JSON schema cannot say: the chosen profiles must be defined
        for name in ("chapter4", "ann"):
            section = config.get(name, {})
            if section.get("profile") not in section.get("profiles", {}):
                lines.append(
                    f"{source}: key '{name}.profile': {section.get('profile')!r} is not "
                    f"defined; expected one of {sorted(section.get('profiles', {}))}"
                )
        chapter4 = config.get("chapter4", {})
        recovery = chapter4.get("recovery", {}).get("profile")
        if recovery not in chapter4.get("profiles", {}):
            lines.append(
                f"{source}: key 'chapter4.recovery.profile': {recovery!r} is not defined; "
                f"expected one of {sorted(chapter4.get('profiles', {}))}"
            )
        for kind, box in chapter4.get("bounds", {}).items():
            for name, (low, high) in box.items():
                if not low < high:
                    lines.append(
                        f"{source}: key 'chapter4.bounds.{kind}.{name}': [{low}, {high}] is "
                        "empty; expected [low, high] with low < high"
                    )
        closed, hrc = config.get("closed_loop", {}), config.get("synthetic", {}).get("hrc", {})
        if config.get("input", {}).get("hrc") == "closed_loop" and closed.get(
            "participants"
        ) != hrc.get("n_participants"):
            lines.append(
                f"{source}: key 'closed_loop.participants': {closed.get('participants')} with "
                f"input.hrc closed_loop; expected synthetic.hrc.n_participants "
                f"({hrc.get('n_participants')}), whose questionnaires the sessions' people answer"
            )
        start = chapter4.get("start")
        if start is not None and not Path(start).is_file():
            lines.append(
                f"{source}: key 'chapter4.start': {start!r} is not a file; expected a YAML "
                "file of pinned starting parameters, or null"
            )
    if lines:
        raise InputError("\n".join(lines))


def _expected(err: jsonschema.ValidationError) -> str:
    parts = [
        f"{k} {err.schema[k]}"
        for k in (
            "type",
            "minimum",
            "maximum",
            "exclusiveMinimum",
            "exclusiveMaximum",
            "const",
            "enum",
        )
        if k in err.schema
    ]
    if "properties" in err.schema:
        parts.append(f"keys {sorted(err.schema['properties'])}")
    return ", ".join(parts) or "a value of the documented form"


def merge(base: Mapping, overlay: Mapping) -> dict:
    """base with overlay's keys laid over it one by one, nested sections merged (as
    Snakemake merges --configfile files over the Snakefile's configfile)."""
    out = dict(base)
    for key, value in overlay.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge(out[key], value)
        else:
            out[key] = value
    return out


class _StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a key given twice in one mapping (PyYAML keeps the
    last silently; YAML 1.2 calls such a file invalid). Hand-written: the maintained
    loaders that refuse duplicates (ruamel.yaml) are not among our dependencies, and this
    is one method."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None,
                    None,
                    f"key {key!r} given twice (first on line {seen[key] + 1})",
                    key_node.start_mark,
                )
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


def read_yaml(path: Path | str) -> dict:
    """One config file as a mapping; InputError with the file and line when it is not
    valid YAML, repeats a key, or is not a mapping of keys."""
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path}: is a directory; expected a YAML config file")
    try:
        document = yaml.load(path.read_text(encoding="utf-8"), Loader=_StrictLoader)
    except FileNotFoundError as err:
        raise InputError(f"{path}: config file not found") from err
    except UnicodeDecodeError as err:
        raise InputError(f"{path}: not UTF-8 text (byte {err.start}); expected YAML") from err
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        expected = "each key once" if "given twice" in problem else "a YAML mapping of keys"
        raise InputError(f"{path}: {where}{problem}; expected {expected}") from err
    if document is None:
        return {}
    if not isinstance(document, dict):
        raise InputError(
            f"{path}: holds a {type(document).__name__}; expected a YAML mapping of keys"
        )
    return document


def load(*paths: Path | str) -> dict:
    """Read YAML configs, each laid over the ones before it, and validate the result."""
    config: dict = {}
    for path in paths:
        config = merge(config, read_yaml(path))
    validate(config, " + ".join(map(str, paths)))
    return config
