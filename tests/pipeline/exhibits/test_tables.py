"""Table builders agree with the analysis functions; comparison verdicts follow the rules."""

import re

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from pipeline import config, registry
from pipeline.exhibits.build import build
from pipeline.exhibits.render import latex, markdown
from pipeline.exhibits.table import format_fixed, format_number, format_p
from pipeline.measures.hrc import car_trials, paired_values, participant_measures
from pipeline.reproduction.compare import compare, read_reported
from pipeline.synthetic.car import simulate_car
from pipeline.synthetic.interviews import simulate_interviews


@pytest.fixture(scope="module")
def with_car(cohort, targets, root):
    orders = pd.read_csv(root / targets["car"]["orders"])
    car = simulate_car(targets["car"], orders, 0.5, seed=4)
    return tuple(pd.concat([a, b], ignore_index=True) for a, b in zip(cohort, car, strict=True))


@pytest.fixture(scope="module")
def measures(with_car):
    return participant_measures(*with_car)


@pytest.fixture(scope="module")
def data(measures, targets, with_car):
    interviews = simulate_interviews(targets["interviews"], 40, 0.7, seed=3)
    return {
        "measures": measures,
        "interviews": interviews,
        "characters": with_car[0],
        "car": car_trials(*with_car),
    }


def test_format_fixed_rounds_half_up_from_shortest_repr():
    assert format_fixed(29 / 40, 2) == "0.73"
    assert format_fixed(2.675, 2) == "2.68"
    assert format_fixed(0.03, 3) == "0.030"


def test_format_p_prints_matlab_clamps():
    assert format_p(0.5, "upper", ".4f") == "0.5"
    assert format_p(0.001, "lower", ".4f") == "1.0000e-03"
    assert format_p(0.02678, None, ".4f") == "0.0268"


def test_format_number_reads_registry_specs():
    assert format_number(2.675, ".2f") == "2.68"  # half up, as the thesis prints
    assert format_number(30.0, "d") == "30"
    assert format_number(1.680241e-05, ".7g") == "1.680241e-05"
    assert format_number(0.1, "g") == "0.1"
    assert format_number(-0.5, "+.1f") == "-0.5" and format_number(0.5, "+.1f") == "+0.5"
    assert format_number(float("inf"), ".2f") == "inf"  # an F with no error variance


def _every_spec(precision, spec):
    return {k: _every_spec(v, spec) if isinstance(v, dict) else spec for k, v in precision.items()}


COUNT_BUILDERS = {"attitudes", "conflict_counts", "interview_crosstab", "car_orders"}
NUMBER = r"-?\d+(?:\.\d+)?(?:e[-+]\d+)?"


@pytest.fixture(scope="module")
def settings(root):
    """The default config with a short sampler for the PyMC table: these tests read its
    layout, not its posterior (100 draws instead of 1,000 take 10 s instead of 38 s)."""
    settings = yaml.safe_load((root / "config" / "config.yaml").read_text())
    settings["bayes_estimation"] |= {"draws": 100, "tune": 100}
    return settings


def test_every_printed_number_follows_the_registry_precision(data, settings):
    """No builder formats a number in code: with every spec of an entry's precision set to
    nine decimals, every number its table prints (alone, as "mean (STD=sd)", as an interval
    "[low, high]" or as a bound "+-b") has nine decimals (the MATLAB JB clamps, printed as the
    thesis prints them, aside)."""
    checked = 0
    for table_id, entry in registry.generic_tables().items():
        if "precision" not in entry.get("options", {}):
            assert entry["builder"] in COUNT_BUILDERS, table_id  # counts print whole
            continue
        nine_decimals = _every_spec(entry["options"]["precision"], ".9f")
        nine = entry | {"options": entry["options"] | {"precision": nine_decimals}}
        built = build(nine, data, 0.05, registry.run_options(entry, settings))
        for cell in built.display.astype(str).to_numpy().ravel():
            parts = re.fullmatch(
                rf"({NUMBER})(?: \(STD=({NUMBER})\))?|\[({NUMBER}), ({NUMBER})\]|\+-({NUMBER})",
                cell,
            )
            if parts is None or cell in ("0.5", "1.0000e-03"):
                continue
            for number in filter(None, parts.groups()):
                assert re.fullmatch(r"-?\d+\.\d{9}", number), (table_id, cell)
                checked += 1
    assert checked > 500


def test_a_quantity_without_a_stated_precision_is_named(data):
    entry = registry.entry("table_5_2")
    precision = dict(entry["options"]["precision"])
    del precision["conflicts"]
    with pytest.raises(ValueError, match=r"table_5_2.*conflicts/mean"):
        build(entry | {"options": {"precision": precision}}, data, 0.05)


def test_descriptives_print_each_measure_at_its_own_precision(data):
    """Table 5.2 prints time's mean with one decimal and its SD with two."""
    built = build(registry.entry("table_5_2"), data, 0.05)
    cell = built.display.set_index("Measure").iloc[0, 0]
    mean, sd = re.fullmatch(r"(\d+\.\d) \(STD=(\d+\.\d\d)\)", cell).groups()
    value = built.values.set_index(["row", "column"]).loc[("completion_time", "negotiation/mean")]
    assert float(mean) == pytest.approx(value["value"], abs=0.05)


def test_every_registry_entry_builds_and_renders(data, settings):
    for table_id, entry in registry.generic_tables().items():
        built = build(entry, data, 0.05, registry.run_options(entry, settings))
        assert not built.display.empty and not built.values.empty
        assert built.values["value"].notna().all()
        assert markdown(registry.title(table_id), "caption", built).startswith("**")
        assert "\\bottomrule" in latex(table_id, "caption", built)


def test_anova_builder_equals_scipy(measures, data):
    built = build(registry.entry("table_A_9"), data, alpha=0.05)
    wide = paired_values(measures, "exp2", "completion_time")
    ref = stats.f_oneway(wide["negotiation"], wide["wizard"])
    values = built.values.set_index(["row", "column"])["value"]
    assert values[("Columns", "F")] == pytest.approx(ref.statistic, rel=1e-10)
    assert values[("Columns", "p")] == pytest.approx(ref.pvalue, rel=1e-8)


def test_descriptives_are_sample_mean_and_sd(measures, data):
    built = build(registry.entry("table_5_9"), data, alpha=0.05)
    wide = paired_values(measures, "exp2", "likeability")
    values = built.values.set_index(["row", "column"])["value"]
    assert values[("likeability", "wizard/mean")] == pytest.approx(wide["wizard"].mean())
    assert values[("likeability", "wizard/sd")] == pytest.approx(np.std(wide["wizard"], ddof=1))


def _reported(rows):
    frame = pd.DataFrame(rows, columns=["table", "row", "column", "printed", "value", "status"])
    frame["value"] = pd.to_numeric(frame["value"])
    return frame


def test_verdicts():
    reported = _reported(
        [
            ("T", "m", "mean", "0.73", 0.73, "ok"),
            ("T", "m", "sd", "0.78", 0.78, "ok"),
            ("T", "m/a", "jb_p", "0.5", 0.5, "ok"),
            ("T", "m/b", "jb_p", "0.5", 0.5, "ok"),
            ("T", "m/a", "jb_h", "", np.nan, "empty"),
            ("T", "x", "F", "84", 8.4, "garbled"),
        ]
    )
    values = pd.DataFrame(
        [
            ("m", "mean", 0.725),
            ("m", "sd", 0.7851),
            ("m/a", "jb_p", 0.5),
            ("m/b", "jb_p", 0.47),
            ("m/a", "jb_h", 0),
            ("x", "F", 8.43),
        ],
        columns=["row", "column", "value"],
    )
    reported["bound"] = ""
    out = compare(reported, "T", values, by_construction={"m"}).set_index(["row", "column"])
    assert out.loc[("m", "mean"), "verdict"] == "match"  # on the rounding boundary
    assert out.loc[("m", "sd"), "verdict"] == "differs"
    assert out.loc[("m/a", "jb_p"), "verdict"] == "match"  # both clamped
    assert out.loc[("m/b", "jb_p"), "verdict"] == "differs"  # 0.47 is not the 0.5 clamp
    assert out.loc[("m/a", "jb_h"), "verdict"] == "not-reported"
    assert out.loc[("x", "F"), "verdict"] == "match"  # garbled "84" read as 8.4, tol 0.05
    assert out.loc[("m", "mean"), "kind"] == "by-construction"
    assert out.loc[("x", "F"), "kind"] == "data"


def test_interview_tables_count_the_codes(data):
    crosstab = build(registry.entry("table_interviews_exp2"), data, alpha=0.05)
    values = crosstab.values.set_index(["row", "column"])["value"]
    assert values[("Q2", "wizard/count")] == 20 and values[("Q3", "no_difference/count")] == 6
    assert crosstab.display.iloc[-1, -1] == "40"  # grand total
    attitudes = build(registry.entry("table_5_5"), data, alpha=0.05)
    assert attitudes.values["value"].sum() == 80  # 40 participants x 2 conditions


def test_conflict_tables_follow_the_counts(data, measures):
    counts = build(registry.entry("table_5_12"), data, alpha=0.05).values
    wide = paired_values(measures, "exp2", "conflicts")
    got = counts.set_index(["row", "column"])["value"]
    assert got[("no_conflicts", "wizard/count")] == (wide["wizard"] == 0).sum()
    assert got[("two_conflicts", "negotiation/count")] == (wide["negotiation"] == 2).sum()
    built = build(registry.entry("table_5_13"), data, alpha=0.05)
    tests = built.values.set_index(["row", "column"])
    n0, n1 = (wide["negotiation"] == 0).sum(), (wide["wizard"] == 0).sum()
    pooled = (n0 + n1) / 80
    z = (n0 / 40 - n1 / 40) / np.sqrt(pooled * (1 - pooled) * (2 / 40))  # Eq 5.1-5.2 by hand
    assert tests.loc[("no_conflicts", "z"), "value"] == pytest.approx(z)
    assert tests.loc[("no_conflicts", "p"), "value"] == pytest.approx(stats.norm.sf(z))


def test_within_subject_table_matches_the_analysis(data, measures):
    from analysis.within_subject import paired_comparison

    built = build(registry.entry("table_within_exp1"), data, alpha=0.05)
    values = built.values.set_index(["row", "column"])["value"]
    wide = paired_values(measures, "exp1", "animacy")
    ref = paired_comparison(wide["negotiation"].to_numpy(), wide["no_negotiation"].to_numpy(), 0.5)
    assert values[("animacy", "t")] == pytest.approx(ref.t)
    assert values[("animacy", "t_p_holm")] >= values[("animacy", "t_p")]
    assert len(built.display) == 8


BAYES = {
    "normalise": "max",
    "runs": 1,
    "lower_is_better": ["completion_time", "conflicts"],
    "rope": {"robot_task_share": 0.1, "completion_time": 0.1, "conflicts": 0.5},
}


def test_bayes_table_labels_tails_by_direction_not_by_argument_order(data):
    entry = registry.entry("table_5_10")
    as_x = build(entry, data, 0.05, {**BAYES, "x": "negotiation"}).values
    as_y = build(entry, data, 0.05, {**BAYES, "x": "wizard"}).values
    pd.testing.assert_frame_equal(as_x, as_y)
    values = as_x.set_index(["row", "column"])["value"]
    parts = [values[("conflicts", c)] for c in ("model_better", "negligible", "human_better")]
    assert sum(parts) == pytest.approx(1.0)


def test_bayes_model_better_is_the_lower_tail_for_times(data, measures):
    from analysis.bayesian import correlated_ttest, normalise

    entry = registry.entry("table_5_10")
    values = build(entry, data, 0.05, {**BAYES, "x": "negotiation"}).values
    wide = paired_values(measures, "exp2", "completion_time")
    x, y = normalise(wide["negotiation"].to_numpy(), wide["wizard"].to_numpy(), "max")
    ref = correlated_ttest(x, y, rope=0.1)  # y - x = wizard - model
    got = values.set_index(["row", "column"])["value"]
    assert got[("completion_time", "model_better")] == pytest.approx(ref.p_above)  # model faster


def test_figures_render_the_same_bytes_twice(measures, tmp_path):
    from pipeline.exhibits.figure_files import save
    from pipeline.exhibits.figures import draw

    entry = registry.entry("fig_5_5")
    outputs = []
    for name in ("a", "b"):
        save(draw(entry, measures), "Figure 5.5: caption. Data: test.", tmp_path / name)
        outputs.append(
            ((tmp_path / f"{name}.png").read_bytes(), (tmp_path / f"{name}.pdf").read_bytes())
        )
    assert outputs[0] == outputs[1]
    assert outputs[0][0][:8] == b"\x89PNG\r\n\x1a\n" and outputs[0][1][:5] == b"%PDF-"


def test_time_per_block_reads_first_and_last_characters(cohort):
    characters, _ = cohort
    built = build(registry.entry("table_time_per_block_exp1"), {"characters": characters}, 0.05)
    values = built.values.set_index(["row", "column"])["value"]
    rows = characters[(characters.experiment == "exp1") & (characters.condition == "negotiation")]
    first = rows[rows.character_order == 1]
    expected = (first.time_s / first.blocks_total).mean()
    assert values[("time_per_block_negotiation/first", "mean")] == pytest.approx(expected)


def test_car_order_anova_equals_scipy(data):
    built = build(registry.entry("table_6_6"), data, alpha=0.05)
    trials = data["car"][data["car"]["condition"] == "wizard"].copy()
    trials["rank"] = trials.groupby("participant")["trial"].rank()
    ref = stats.f_oneway(*[g["completion_time"] for _, g in trials.groupby("rank")])
    values = built.values.set_index(["row", "column"])["value"]
    assert values[("Columns", "F")] == pytest.approx(ref.statistic, rel=1e-10)
    assert values[("order_wizard", "p")] == pytest.approx(ref.pvalue, rel=1e-8)


def test_car_mixed_model_equals_statsmodels(data):
    import statsmodels.formula.api as smf

    built = build(registry.entry("table_mixed_car"), data, alpha=0.05)
    trials = data["car"].assign(wizard=(data["car"]["condition"] == "wizard").astype(float))
    ref = smf.mixedlm(
        "completion_time ~ wizard + trial", trials, groups=trials["participant"]
    ).fit()
    values = built.values.set_index(["row", "column"])["value"]
    assert values[("completion_time", "wizard_effect")] == pytest.approx(ref.params["wizard"])
    assert values[("completion_time", "position_slope")] == pytest.approx(ref.params["trial"])


def test_a_degenerate_proportion_is_na_with_its_reason_not_a_crash(measures):
    """Nobody without a conflict in either condition: that row's z is undefined."""
    data = measures.copy()
    conflicts = (data["experiment"] == "exp2") & (data["measure"] == "conflicts")
    data.loc[conflicts, "value"] = data.loc[conflicts, "value"].clip(lower=1)
    built = build(registry.entry("table_5_13"), {"measures": data}, alpha=0.05)
    row = built.display.set_index("Number of Conflicts").loc["no conflicts"]
    assert row["z"] == "n/a"
    assert any("pooled proportion is 0 or 1" in note for note in built.notes)
    assert "no_conflicts" not in set(built.values["row"])
    assert (built.display["z"] != "n/a").sum() >= 1  # the other rows are still computed


def test_a_zero_rope_is_a_valid_setting_and_leaves_two_tails(data, root):
    from pipeline import config as pipeline_config

    base = yaml.safe_load((root / "config/config.yaml").read_text())
    base["bayes"]["rope"] = dict.fromkeys(base["bayes"]["rope"], 0)
    pipeline_config.validate(base, "config with rope 0")  # raises InputError if refused
    values = build(
        registry.entry("table_5_10"),
        data,
        0.05,
        {**BAYES, "x": "negotiation", "rope": base["bayes"]["rope"]},
    )
    got = values.values.set_index(["row", "column"])["value"]
    for measure in BAYES["rope"]:
        assert got[(measure, "negligible")] == 0
        assert got[(measure, "model_better")] + got[(measure, "human_better")] == pytest.approx(1)


def test_bayes_defaults_label_by_the_higher_model_and_leave_conflicts_unscaled(
    data, measures, root
):
    """The config's defaults (the conventions the thesis's numbers settle): "Model is better"
    is P(model - other > ROPE) for every measure, conflicts are compared unscaled, and in
    Table 5.10 the completion times are divided by 1000 and the task shares unscaled."""
    from analysis.bayesian import correlated_ttest

    loaded = config.load(root / "config" / "config.yaml")
    entry = registry.entry("table_5_10")
    defaults = registry.run_options(entry, loaded)
    got = build(entry, data, 0.05, defaults).values
    got = got.set_index(["row", "column"])["value"]
    time = paired_values(measures, "exp2", "completion_time")
    x, y = time["negotiation"].to_numpy() / 1000, time["wizard"].to_numpy() / 1000
    assert got[("completion_time", "model_better")] == pytest.approx(
        correlated_ttest(x, y, rope=0.1).p_below  # wizard - model < -rope: model higher
    )
    share = paired_values(measures, "exp2", "robot_task_share")
    unscaled = correlated_ttest(share["negotiation"].to_numpy(), share["wizard"].to_numpy(), 0.1)
    assert got[("robot_task_share", "negligible")] == pytest.approx(unscaled.p_rope)
    # Table 6.8 keeps the section's defaults: its time by the maximum
    assert registry.run_options(registry.entry("table_6_8"), loaded).get("divisor") is None
    conflicts = paired_values(measures, "exp2", "conflicts")
    raw = correlated_ttest(
        conflicts["negotiation"].to_numpy(), conflicts["wizard"].to_numpy(), rope=0.5
    )
    assert got[("conflicts", "negligible")] == pytest.approx(raw.p_rope)
    assert got[("conflicts", "model_better")] == pytest.approx(raw.p_below)


def test_the_estimate_takes_the_baycomp_tables_data_conventions_not_its_tests(root):
    """`{section: [keys]}` in config_section: the PyMC table gets the bayes section's
    normalisation and ROPE with Table 5.10's overrides, not baycomp's x and runs."""
    loaded = config.load(root / "config" / "config.yaml")
    options = registry.run_options(registry.entry("table_bayes_estimation_exp2"), loaded)
    assert not {"x", "runs"} & set(options)
    assert options["divisor"] == {"completion_time": 1000}  # Table 5.10's override
    assert options["rope"] == loaded["bayes"]["rope"]
    assert options["draws"] == loaded["bayes_estimation"]["draws"]


def test_anova_tables_print_each_column_at_the_registry_precision(data):
    """Appendix A prints F with two decimals and SS, MS and p with six significant digits;
    the values (and so the CSV) keep every digit."""
    entry = registry.entry("table_A_1")
    precision = entry["options"]["precision"]
    assert precision["F"] == ".2f" and precision["p"] == ".6g"
    built = build(entry, data, alpha=0.05, options=entry["options"])
    f_printed = built.display.loc[built.display.Source == "Columns", "F"].iloc[0]
    f_value = built.values.set_index(["row", "column"]).loc[("Columns", "F"), "value"]
    assert f_printed == f"{f_value:.2f}" and len(f_printed.split(".")[1]) == 2
    assert f_value != float(f_printed)  # the value is not the rounded print
    ss = built.display.loc[built.display.Source == "Error", "SS"].iloc[0]
    assert len(ss.replace(".", "").lstrip("0")) <= 6
    assert built.display.loc[built.display.Source == "Total", "F"].iloc[0] == ""


def test_word_count_figures_draw_the_printed_counts(root):
    """Figures 5.6-5.7's counterpart: one panel per condition, one bar per word the text
    counts, its length the printed count, most frequent first."""
    from pipeline.exhibits.figures import draw

    reported = read_reported(root / "data" / "reported" / "thesis_numbers.csv")
    fig = draw(registry.entry("fig_words_exp2"), reported)
    panels = {ax.get_title(): ax for ax in fig.axes}
    assert set(panels) == {"With negotiation", "Human decision-maker"}
    for title, expected in (
        ("With negotiation", {"waiting": 21, "slower": 4, "hesitant": 3, "calmer": 1}),
        (
            "Human decision-maker",
            {"faster": 15, "quicker": 6, "snappier": 1, "wilder": 1, "determined": 1},
        ),
    ):
        ax = panels[title]
        words = [t.get_text() for t in ax.get_yticklabels()]
        widths = [p.get_width() for p in ax.patches]
        assert dict(zip(words, widths, strict=True)) == expected
        assert widths[-1] == max(widths)  # barh draws bottom-up: the most frequent on top
