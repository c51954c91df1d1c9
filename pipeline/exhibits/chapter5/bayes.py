"""The Bayesian comparisons of Tables 5.10-5.11 (reused by 6.8-6.9): baycomp's correlated
t-test with a ROPE, and the PyMC estimate beside it. Builder signature as in
``pipeline.exhibits.build``.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from analysis.bayesian import correlated_ttest
from analysis.bayesian import normalise as normalise_pair
from pipeline import progress, seeds
from pipeline.constants import HRC_CONDITIONS, MEASURE_LABELS
from pipeline.exhibits.table import BuiltTable, formatted, long_values
from pipeline.measures.hrc import paired_values

BAYES_COLUMNS = ("model_better", "negligible", "human_better")


def normalisation_of(measure: str, default: str, exceptions: Mapping[str, str] | None) -> str:
    """The rescaling of one measure: its entry in bayes.normalise_measures, else the default."""
    return (exceptions or {}).get(measure, default)


OTHER_LABEL = {"exp1": "Without negotiation", "exp2": "Human", "car": "Human"}


def bayes_rope(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    *,
    x: str,
    normalise: str,
    runs: int,
    rope: Mapping[str, float],
    lower_is_better: list[str],
    precision: Mapping[str, str],
    divisor: Mapping[str, float] | None = None,
    normalise_measures: Mapping[str, str] | None = None,
) -> BuiltTable:
    """Tables 5.10 / 5.11 / 6.8 / 6.9: Bayesian correlated t-test of the model against the other
    condition with a ROPE, every convention the thesis leaves implicit set in the config
    (``normalise_measures`` names the measures rescaled otherwise than ``normalise``)."""
    conditions = HRC_CONDITIONS[experiment]
    model = conditions[0]  # the architecture's condition: negotiation, or model (car task)
    if x not in (*HRC_CONDITIONS["exp2"], *conditions):
        raise ValueError(f"bayes.x must be one of {list(conditions)}, got {x!r}")
    # bayes.x names the model's side as "negotiation" and the human's as "wizard"
    x = x if x in conditions else (model if x == "negotiation" else "wizard")
    y = next(c for c in conditions if c != x)
    rows, records = [], []
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        nx, ny = normalise_pair(
            wide[x].to_numpy(),
            wide[y].to_numpy(),
            normalisation_of(measure, normalise, normalise_measures),
            (divisor or {}).get(measure),
        )
        result = correlated_ttest(nx, ny, rope=rope[measure], runs=runs)
        # which tail means "the model is better" depends on the measure's direction
        model_higher, model_lower = result.higher_lower(of_y=y == model)
        if measure in lower_is_better:
            model_better, other_better = model_lower, model_higher
        else:
            model_better, other_better = model_higher, model_lower
        values = dict(zip(BAYES_COLUMNS, (model_better, result.p_rope, other_better), strict=True))
        records += [(measure, k, v) for k, v in values.items()] + [(measure, "rope", rope[measure])]
        printed = {
            k: formatted(v, precision, k) for k, v in (values | {"rope": rope[measure]}).items()
        }
        rows.append(
            {
                "Measure": MEASURE_LABELS[measure],
                "Model is better": printed["model_better"],
                "Difference is negligible": printed["negligible"],
                f"{OTHER_LABEL[experiment]} is better": printed["human_better"],
                "ROPE": printed["rope"],
            }
        )
    exceptions = "".join(
        f"; {m}: {how}" for m, how in (normalise_measures or {}).items() if m in items
    )
    lower = ", ".join(m for m in lower_is_better if m in items)
    notes = (
        f"baycomp correlated t-test of {y} minus {x} (Nadeau-Bengio correction with "
        f"{runs} run(s)), data normalised: {normalise}{exceptions}. 'Model is better' is the "
        "probability that the model's value is the higher by more than the ROPE"
        + (f", the lower for {lower} (lower is better)." if lower else "."),
    )
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)


def bayes_estimation(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    *,
    normalise: str,
    rope: Mapping[str, float],
    lower_is_better: list[str],
    seed: int,
    draws: int,
    tune: int,
    chains: int,
    target_accept: float,
    hdi_prob: float,
    precision: Mapping[str, str],
    normal_likelihood: list[str] = (),
    divisor: Mapping[str, float] | None = None,
    normalise_measures: Mapping[str, str] | None = None,
) -> BuiltTable:
    """PyMC estimate of the model-minus-other difference per measure, on the same
    normalised data and ROPE as the baycomp table, with a 95% HDI (beside Tables 5.10-5.11;
    the baycomp test's own settings, `bayes.x` and `bayes.runs`, have no part in it)."""
    # imported here: PyMC takes seconds to import, and only this table needs it
    from analysis.bayes_estimation import PairedDifferenceModel, SamplerSettings

    settings = SamplerSettings(
        draws=draws, tune=tune, chains=chains, target_accept=target_accept, hdi_prob=hdi_prob
    )
    model_condition, other = HRC_CONDITIONS[experiment]  # the architecture's side first
    models: dict[str, object] = {}
    rows, records = [], []
    for k, measure in enumerate(progress.bar(iterable=items, desc="PyMC", leave=False)):
        wide = paired_values(measures, experiment, measure)
        model_values, other_values = normalise_pair(
            wide[model_condition].to_numpy(),
            wide[other].to_numpy(),
            normalisation_of(measure, normalise, normalise_measures),
            (divisor or {}).get(measure),
        )
        d = model_values - other_values  # model minus the other condition
        likelihood = "normal" if measure in normal_likelihood else "student_t"
        model = models.setdefault(likelihood, PairedDifferenceModel(d.size, likelihood))
        fit = model.fit(d, rope[measure], seeds.integer(seed, "bayes_estimation", k), settings)
        better = fit.p_below if measure in lower_is_better else fit.p_above
        worse = fit.p_above if measure in lower_is_better else fit.p_below
        records += [
            (measure, "mean", fit.mean),
            (measure, "model_better", better),
            (measure, "negligible", fit.p_rope),
            (measure, "other_better", worse),
        ]
        printed = {
            key: formatted(value, precision, key)
            for key, value in (
                ("mean", fit.mean),
                ("hdi_low", fit.hdi_low),
                ("hdi_high", fit.hdi_high),
                ("model_better", better),
                ("negligible", fit.p_rope),
                ("other_better", worse),
                ("rope", rope[measure]),
                ("r_hat", fit.r_hat),
                ("ess_bulk", fit.ess_bulk),
            )
        }
        rows.append(
            {
                "Measure": MEASURE_LABELS[measure],
                "Model - other (posterior mean)": printed["mean"],
                f"{hdi_prob:.0%} HDI": f"[{printed['hdi_low']}, {printed['hdi_high']}]",
                "Model is better": printed["model_better"],
                "Inside ROPE": printed["negligible"],
                f"{OTHER_LABEL[experiment]} is better": printed["other_better"],
                "ROPE": printed["rope"],
                "R-hat": printed["r_hat"],
                "ESS": printed["ess_bulk"],
            }
        )
    notes = (
        "Student-t model of the paired differences (analysis/bayes_estimation.py), on data "
        f"normalised: {normalise}; probabilities are shares of posterior draws of the mean "
        "difference beyond or inside the ROPE.",
        f"Sampler: {settings.describe()}; one seed per measure from the run's seed {seed} "
        "(stream 'bayes_estimation', pipeline/seeds.py).",
        "Normal instead of Student-t likelihood for: "
        + (", ".join(normal_likelihood) or "none")
        + " (differences of counts, mostly exact ties).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)
