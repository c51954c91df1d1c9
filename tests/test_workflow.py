"""The Snakemake workflow end to end, in a scratch directory (a few seconds per run)."""

import re
import shutil
import subprocess
import sys

import pandas as pd
import pytest
import yaml

from pipeline import registry
from pipeline.ingest.motion import write_parquet
from pipeline.io import sha256
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from pipeline.synthetic.motion import MotionSettings, simulate_motion
from tests.conftest import ROOT


def snakemake(workdir, *args):
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "snakemake",
            "--snakefile",
            str(ROOT / "Snakefile"),
            "--cores",
            "2",
            *args,
        ],
        cwd=workdir,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=600,
    )


def job_counts(output: str) -> dict[str, int]:
    if "Nothing to be done" in output:
        return {}
    table = output.split("Job stats:")[1].split("\n\n")[0]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


@pytest.fixture
def workdir(tmp_path):
    shutil.copytree(ROOT / "config", tmp_path / "config")
    for shipped in ("reported", "chapter4"):
        shutil.copytree(ROOT / "data" / shipped, tmp_path / "data" / shipped)
    return tmp_path


def test_dry_run_lists_every_table(workdir):
    result = snakemake(workdir, "-n")
    assert result.returncode == 0, result.stdout
    counts = job_counts(result.stdout)
    assert counts["table"] == len(registry.generic_tables())
    assert counts["figure"] == len(registry.generic_figures())
    assert counts["synthetic_hrc"] == 1 and counts["ledger"] == 1
    assert counts["synthetic_interviews"] == 1 and counts["report"] == 1
    assert counts["manifest"] == 1
    assert counts["synthetic_motion"] == 2 and counts["motion_fit_input"] == 2
    assert counts["motion_summary"] == 1 and counts["motion_figure"] == 4
    replicates = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["chapter4"][
        "replicates"
    ]
    assert counts["fit_policy"] == len(INDIVIDUAL_MODELS) * replicates
    assert counts["fit_negotiation"] == len(NEGOTIATION_LAYERS) * replicates
    assert counts["chapter4_tables"] == 1 and counts["chapter4_figures"] == 1
    assert counts["total"] == sum(v for k, v in counts.items() if k != "total")


def test_one_table_builds_only_what_it_needs(workdir):
    dry = snakemake(workdir, "-n", "reports/tables/table_A_1.md")
    expected = {
        "synthetic_hrc": 1,
        "synthetic_interviews": 1,
        "validate_hrc": 1,
        "hrc_measures": 1,
        "table": 1,
        "total": 5,
    }
    assert job_counts(dry.stdout) == expected
    run = snakemake(workdir, "reports/tables/table_A_1.md")
    assert run.returncode == 0, run.stdout
    built = sorted(p.name for p in (workdir / "reports" / "tables").iterdir())
    assert built == ["table_A_1.csv", "table_A_1.md", "table_A_1.tex"]
    text = (workdir / "reports" / "tables" / "table_A_1.md").read_text()
    assert "synthetic cohort, seed 20240101" in text and "| Columns" in text
    assert "\\toprule" in (workdir / "reports" / "tables" / "table_A_1.tex").read_text()


def _real_hrc(workdir, characters, questionnaire):
    """The two HRC tables as a user's files, and real.yaml pointing the config at them."""
    raw = workdir / "data" / "raw"
    raw.mkdir(parents=True, exist_ok=True)
    characters.to_csv(raw / "hrc_characters.csv", index=False)
    questionnaire.to_csv(raw / "questionnaire_items.csv", index=False)
    config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
    config["input"]["hrc"] = {
        "characters": "data/raw/hrc_characters.csv",
        "questionnaire": "data/raw/questionnaire_items.csv",
    }
    (workdir / "real.yaml").write_text(yaml.safe_dump(config))
    return raw


def test_malformed_csv_stops_with_one_message_and_no_output(workdir, cohort):
    characters, questionnaire = cohort
    bad = questionnaire.copy()
    bad.loc[12, "score"] = 7
    raw = _real_hrc(workdir, characters, bad)
    result = snakemake(workdir, "reports/tables/table_5_9.md", "--configfile", "real.yaml")
    assert result.returncode != 0
    errors = [ln for ln in result.stdout.splitlines() if ln.startswith("error: ")]
    assert len(errors) == 1
    assert "questionnaire_items.csv: column 'score': rows 13 (file lines 14)" in errors[0]
    assert not (workdir / "results" / "hrc" / "participant_measures.csv").exists()
    assert not (workdir / "reports" / "tables").exists()
    assert pd.read_csv(raw / "questionnaire_items.csv").loc[12, "score"] == 7  # input untouched


def _hashes(folder) -> dict[str, str]:
    return {str(p.relative_to(folder)): sha256(p) for p in sorted(folder.rglob("*")) if p.is_file()}


def test_after_a_good_run_a_bad_or_deleted_input_stops_before_any_result_changes(workdir, cohort):
    characters, questionnaire = cohort
    raw = _real_hrc(workdir, characters, questionnaire)
    target = ("reports/tables/table_5_1.md", "--configfile", "real.yaml")
    good = snakemake(workdir, *target)
    assert good.returncode == 0, good.stdout
    table = (workdir / "reports/tables/table_5_1.md").read_text()
    assert "data/raw/hrc_characters.csv and data/raw/questionnaire_items.csv" in table
    before = _hashes(workdir / "reports") | _hashes(workdir / "results" / "hrc")

    bad = characters.copy()
    bad.loc[3, "time_s"] = 1e12  # passes the schema (a time > 0), not the design
    bad.to_csv(raw / "hrc_characters.csv", index=False)
    failed = snakemake(workdir, *target)
    assert failed.returncode != 0
    errors = [ln for ln in failed.stdout.splitlines() if ln.startswith("error: ")]
    assert len(errors) == 1 and "hrc_characters.csv: column 'time_s': rows 4" in errors[0]
    assert "rule validate_hrc" in failed.stdout or "validate_hrc" in failed.stdout
    assert _hashes(workdir / "reports") | _hashes(workdir / "results" / "hrc") == before
    assert not [p for p in workdir.rglob("*.tmp*")]  # no temporary file left behind

    (raw / "questionnaire_items.csv").unlink()
    missing = snakemake(workdir, *target)
    assert missing.returncode != 0
    assert "error: config input.hrc: data/raw/questionnaire_items.csv: file not found" in (
        missing.stdout
    )
    assert _hashes(workdir / "reports") | _hashes(workdir / "results" / "hrc") == before

    # Fixed, with one time changed: the table is rebuilt from the new data, though the failed
    # validation had removed the typed copies (Snakemake alone would see nothing to do).
    questionnaire.to_csv(raw / "questionnaire_items.csv", index=False)
    fixed = characters.copy()
    first = characters["participant"] == characters["participant"].iat[0]
    fixed.loc[first & (characters["condition"] == "negotiation"), "time_s"] *= 1.5
    fixed.to_csv(raw / "hrc_characters.csv", index=False)
    rebuilt = snakemake(workdir, *target)
    assert rebuilt.returncode == 0, rebuilt.stdout
    assert (workdir / "reports/tables/table_5_1.md").read_text() != table


def test_bad_config_stops_naming_the_key(workdir):
    config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
    config["synthetic"]["hrc"]["within_subject_correlation"] = 3
    (workdir / "bad.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(workdir, "--configfile", "bad.yaml", "-n")
    assert result.returncode != 0
    assert "key 'synthetic.hrc.within_subject_correlation'" in result.stdout
    assert "less than 1" in result.stdout or "exclusiveMaximum" in result.stdout


def test_real_motion_logs_replace_the_synthetic_ones(workdir):
    small = MotionSettings(individuals_per_condition=1, dyads_per_condition=1)
    dirs = {}
    for experiment in ("individual", "dyadic"):
        tables = simulate_motion(experiment, 5, small)
        if experiment == "dyadic":
            tables["picks"].loc[3, "t_grasp"] = -1.0
        dirs[experiment] = f"data/raw/motion/{experiment}"
        for name in ("samples", "blocks", "picks", "participants"):
            write_parquet(workdir / dirs[experiment] / f"{name}.parquet", tables[name])
    config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
    config["input"]["motion"] = dirs
    (workdir / "real.yaml").write_text(yaml.safe_dump(config))
    good = snakemake(
        workdir, "results/motion/individual/fit_input.parquet", "--configfile", "real.yaml"
    )
    assert good.returncode == 0, good.stdout
    fit = pd.read_parquet(workdir / "results/motion/individual/fit_input.parquet")
    assert {"next_block", "wrist_x"} <= set(fit.columns) and fit["next_block"].max() <= 7
    bad = snakemake(workdir, "results/motion/dyadic/fit_input.parquet", "--configfile", "real.yaml")
    assert bad.returncode != 0
    errors = [ln for ln in bad.stdout.splitlines() if ln.startswith("error: ")]
    assert len(errors) == 1 and "picks.parquet: column 't_grasp': rows 4:" in errors[0]
    assert not (workdir / "results/motion/dyadic/fit_input.parquet").exists()
    assert not (workdir / "data/raw/synthetic").exists()


def _checkout(target):
    """A copy of the project's tracked files (a checkout) at target."""
    files = subprocess.run(
        ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    for name in files:
        if (ROOT / name).is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target / name)
    return target


def _in(project, *args):
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", *args],
        cwd=project,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def built_template(tmp_path_factory):
    """A checkout whose every output exists and is up to date in Snakemake's records
    (placeholders marked done with --touch): what a finished run leaves, in seconds.
    Built once; each test edits its own copy (``built_checkout``)."""
    project = _checkout(tmp_path_factory.mktemp("built") / "a")
    summary = _in(project, "--summary")
    assert summary.returncode == 0, summary.stderr
    for line in summary.stdout.splitlines()[1:]:
        path = project / line.split("\t")[0]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
    touched = _in(project, "--touch", "--forceall")  # every job's params and code recorded
    assert touched.returncode == 0, touched.stderr
    assert job_counts(_in(project, "-n").stdout) == {}
    return project


@pytest.fixture
def built_checkout(built_template, tmp_path):
    """A private copy of the built checkout; copy2 keeps every file's mtime, as a move does."""
    project = tmp_path / "a"
    shutil.copytree(built_template, project, symlinks=True)
    return project


def _planned(project, *args) -> set[str]:
    result = _in(project, "-n", *args)
    assert result.returncode == 0, result.stdout + result.stderr
    return set(job_counts(result.stdout)) - {"total", "all"}


def test_a_rope_change_reruns_only_the_bayesian_tables_and_what_collects_them(built_checkout):
    (built_checkout / "rope.yaml").write_text("bayes:\n  rope:\n    conflicts: 0.4\n")
    result = _in(built_checkout, "-n", "--configfile", "rope.yaml")
    planned = job_counts(result.stdout)
    expected = {"table", "rope_sensitivity", "ledger", "report", "manifest"}
    assert set(planned) - {"total", "all"} == expected
    bayesian = [t for t, e in registry.generic_tables().items() if "bayes" in str(e)]
    assert planned["table"] == len(bayesian) == 5
    assert all(f"table={t}" in result.stdout for t in bayesian)


def test_a_power_setting_reruns_the_power_table_not_the_sessions(built_checkout):
    (built_checkout / "power.yaml").write_text("closed_loop:\n  power:\n    smallest_d: 0.3\n")
    planned = _planned(built_checkout, "--configfile", "power.yaml")
    assert planned == {"closed_loop_power", "report", "manifest"}


def test_a_report_code_edit_reruns_only_the_report(built_checkout):
    page = built_checkout / "pipeline" / "report" / "page.py"
    page.write_text(page.read_text().replace('"""The HTML report', '"""The  HTML report', 1))
    assert _planned(built_checkout) == {"report", "manifest"}


def test_an_analysis_edit_reruns_the_tables_not_the_fits(built_checkout):
    module = built_checkout / "analysis" / "normality.py"
    module.write_text(module.read_text() + "\n")
    planned = _planned(built_checkout)
    assert "table" in planned and "ledger" in planned
    assert not planned & {"fit_policy", "fit_negotiation", "synthetic_motion", "synthetic_hrc"}


def test_a_layer_edit_refits_the_layers_not_the_policies_or_the_motion_logs(built_checkout):
    module = built_checkout / "dnf_core" / "negotiation.py"
    module.write_text(module.read_text() + "\n")
    planned = _planned(built_checkout)
    assert {"fit_negotiation", "closed_loop_sessions", "chapter4_tables"} <= planned
    assert not planned & {
        "fit_policy", "score_colour", "synthetic_motion", "validate_motion", "motion_fit_input",
    }  # fmt: skip


def test_a_fit_input_edit_leaves_the_motion_logs_and_their_validation(built_checkout):
    module = built_checkout / "pipeline" / "measures" / "motion.py"
    module.write_text(module.read_text() + "\n")
    planned = _planned(built_checkout)
    assert {"motion_fit_input", "fit_policy"} <= planned
    assert not planned & {"synthetic_motion", "validate_motion"}


def test_a_label_edit_of_chapters_5_6_reruns_their_tables_not_the_motion_logs_or_fits(
    built_checkout,
):
    """pipeline/constants.py holds the HRC experiments' constants only; the motion logs and the
    fits import Chapter 4's from pipeline.motion_study and the characters' from
    pipeline.characters, so their fingerprints do not see this edit."""
    module = built_checkout / "pipeline" / "constants.py"
    text = module.read_text()
    module.write_text(text.replace('"Task Completion Time"', '"Task completion time"', 1))
    planned = _planned(built_checkout)
    assert {"synthetic_hrc", "table", "ledger"} <= planned
    motion_chain = {"synthetic_motion", "validate_motion", "motion_fit_input"}
    assert not planned & (motion_chain | {"fit_policy", "fit_negotiation", "fit_ann", "recover"})


def test_a_comparison_edit_rerenders_the_network_tables_without_retraining(built_checkout):
    module = built_checkout / "pipeline" / "reproduction" / "compare.py"
    module.write_text(module.read_text() + "\n")
    planned = _planned(built_checkout)
    assert {"ann_tables", "chapter4_tables", "ledger"} <= planned
    assert not planned & {"ann_search", "fit_ann", "fit_policy", "fit_negotiation"}


def test_a_caption_edit_reruns_that_exhibit_and_what_collects_it(built_checkout):
    """The registry is the rules' parameters, not code: one word of Table 5.2's caption
    reruns its table, the ledger that reads its comparison, the report and the manifest."""
    path = built_checkout / "pipeline" / "registry.yaml"
    text = path.read_text()
    start = text.index("- id: table_5_2\n")
    caption = text.index('caption: "', start) + len('caption: "')
    path.write_text(text[:caption] + "Objective: " + text[caption:])
    counts = job_counts(_in(built_checkout, "-n").stdout)
    assert counts == {"table": 1, "ledger": 1, "report": 1, "manifest": 1, "all": 1, "total": 5}


def test_a_chapter_4_caption_edit_does_not_refit(built_checkout):
    path = built_checkout / "pipeline" / "registry.yaml"
    text = path.read_text()
    start = text.index("- id: fig_conflicts\n")
    caption = text.index('caption: "', start) + len('caption: "')
    path.write_text(text[:caption] + "Predicted conflicts: " + text[caption:])
    planned = _planned(built_checkout)
    assert "chapter4_tables" in planned
    assert not planned & {"fit_policy", "fit_negotiation", "recover", "fit_ann", "table", "figure"}


def test_a_moved_checkout_plans_nothing(built_checkout, tmp_path):
    moved = tmp_path / "elsewhere" / "b"
    moved.parent.mkdir()
    built_checkout.rename(moved)
    assert _planned(moved) == set()


def test_the_closed_loop_source_builds_a_table_from_the_sessions(workdir):
    (workdir / "config" / "closed.yaml").write_text("input:\n  hrc: closed_loop\n")
    result = snakemake(
        workdir, "-n", "-p", "reports/tables/table_A_1.md", "--configfile", "config/closed.yaml"
    )
    assert result.returncode == 0, result.stdout
    counts = job_counts(result.stdout)
    assert counts["closed_loop_sessions"] == 1 and counts["closed_loop_input"] == 1
    assert counts["fit_policy"] == 1 and counts["fit_negotiation"] == 1  # the robot's models
    assert counts["synthetic_hrc"] == 1  # the questionnaires stay calibrated
    assert "data/raw/closed_loop/hrc_characters.csv" in result.stdout
    assert "--simulated exp1 exp2 car" in result.stdout  # their objective numbers are data


# The rules a Slurm run sends alone: each runs long enough that its own job costs little.
ALONE_ON_SLURM = {
    "all",
    "ann_search",
    "calibrate_pace",
    "closed_loop_input",
    "closed_loop_sessions",
    "fit_ann",
    "fit_negotiation",
    "fit_policy",
    "recover",
}


@pytest.mark.parametrize("hrc", ["synthetic", "closed_loop"])
def test_the_slurm_profiles_send_the_short_jobs_as_three_group_jobs(workdir, hrc):
    """The rules' groups with the profiles' group-components form valid group jobs (no path
    leaves a group and comes back, which Snakemake refuses) for either HRC source."""
    profiles = [
        yaml.safe_load((ROOT / "profiles" / name / "config.yaml").read_text())
        for name in ("slurm", "slurm-local")
    ]
    assert profiles[0]["group-components"] == profiles[1]["group-components"]
    components = [f"{k}={v}" for k, v in profiles[0]["group-components"].items()]
    (workdir / "config" / "source.yaml").write_text(f"input:\n  hrc: {hrc}\n")
    result = snakemake(
        workdir, "-n", "--group-components", *components, "--configfile", "config/source.yaml"
    )
    assert result.returncode == 0, result.stdout
    assert sorted(re.findall(r"Group job (\w+) ", result.stdout)) == [
        "exhibits",
        "hrc_inputs",
        "inputs",
    ]
    alone = set(re.findall(r"^rule (\w+):", result.stdout, re.M))  # group members are indented
    assert alone <= ALONE_ON_SLURM and {"fit_policy", "closed_loop_sessions"} <= alone


def test_only_the_comparisons_of_real_inputs_are_marked_real_for_the_claims(workdir):
    """Own HRC files beside the synthetic motion logs and interviews: the ledger marks the
    Chapter 5-6 and Appendix A comparisons real, and neither Chapter 4's nor the interviews'."""
    for name in ("characters", "questionnaire"):
        (workdir / "data" / "own").mkdir(exist_ok=True)
        (workdir / "data" / "own" / f"{name}.csv").write_text("participant\n")
    (workdir / "config" / "own.yaml").write_text(
        "input:\n  hrc: {characters: data/own/characters.csv,"
        " questionnaire: data/own/questionnaire.csv}\n"
    )
    own = snakemake(workdir, "-n", "-p", "reports/ledger.csv", "--configfile", "config/own.yaml")
    assert own.returncode == 0, own.stdout
    command = next(ln for ln in own.stdout.splitlines() if "python -m pipeline ledger" in ln)
    real = set(re.search(r"--real-comparisons ([^-]+) --", command)[1].split())
    expected = {
        f"reports/comparison/{t}.csv"
        for t, e in registry.tables().items()
        if registry.compared(e) and e["chapter"] != "4" and e.get("dataset") != "interviews"
    }
    assert real == expected and "reports/comparison/table_5_2.csv" in real
    default = snakemake(workdir, "-n", "-p", "reports/ledger.csv")
    assert default.returncode == 0, default.stdout
    assert "--real-comparisons" not in default.stdout
