"""Step: Figs 3.4, 4.3-4.5 and a trial animation from this run's fits; with --shipped,
Figs 4.3-4.5 alone from the shipped reference fits."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.reference import provenance_note, read_shipped
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import Chapter4Settings, prepare
from pipeline.cli.arguments import json_value
from pipeline.cli.chapter4_outputs import fit_inputs
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.figures import kernel_shapes, model_figures


def _figures(args: argparse.Namespace) -> None:
    """From the shipped reference fits (--shipped) the figures are the reference_figures
    rule's, with no animation, and their captions say where the fits come from."""
    settings = Chapter4Settings(seed=args.seed, **args.settings)
    individual = prepare(settings, Path(args.individual_fit_input), "distance", False, False)
    dyadic = prepare(settings, Path(args.dyadic_fit_input), "distance", False, True)
    built = model_figures(
        individual,
        FitResult.read(args.distance_fit),
        dyadic,
        FitResult.read(args.negotiation_fit),
    )
    if args.shipped:
        note = " " + provenance_note(read_shipped(Path(args.shipped))[0], fit_inputs(args))
        del built["trial_animation"]
        built = {name: (fig, detail + note) for name, (fig, detail) in built.items()}
        write_rule_exhibits("reference_figures", built, args)
    else:
        built["kernel_shapes"] = kernel_shapes()
        write_rule_exhibits("chapter4_figures", built, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("chapter4-figures", help="Figs 3.4, 4.3-4.5 and a trial animation")
    for name, what in (
        ("individual-fit-input", "results/motion/individual/: the fitting input"),
        ("dyadic-fit-input", "results/motion/dyadic/: the fitting input"),
        ("distance-fit", "fit JSON of the Distance model"),
        ("negotiation-fit", "fit JSON of the negotiation layer, Distance condition"),
        ("data-label", "data source named in the captions"),
        ("figures-dir", "output directory"),
    ):
        p.add_argument(f"--{name}", required=True, help=what)
    p.add_argument("--seed", type=int, required=True, help="the run's seed (the split)")
    p.add_argument("--settings", type=json_value, required=True, help="JSON, as for fit-policy")
    p.add_argument(
        "--shipped",
        help="data/chapter4/reference_fits, when the two fits are shipped reference fits: "
        "writes the reference_figures rule's Figs 4.3-4.5 alone",
    )
    p.set_defaults(func=_figures)
