import copy

import pytest
import yaml

from pipeline import config
from pipeline.errors import InputError


@pytest.fixture
def good(root):
    return yaml.safe_load((root / "config" / "config.yaml").read_text())


def test_shipped_configs_are_valid(root):
    config.load(root / "config" / "config.yaml")
    for overlay in ("test.yaml", "thesis_profile.yaml", "bayes_as_stated.yaml", "closed_loop.yaml"):
        config.load(root / "config" / "config.yaml", root / "config" / overlay)


def test_an_overlay_states_only_what_differs(root):
    base = yaml.safe_load((root / "config" / "config.yaml").read_text())
    overlay = yaml.safe_load((root / "config" / "test.yaml").read_text())
    merged = config.load(root / "config" / "config.yaml", root / "config" / "test.yaml")
    assert merged["seed"] == overlay["seed"] != base["seed"]
    assert merged["synthetic"]["motion"]["dyads_per_condition"] == 3
    # keys the overlay leaves out keep the base's values, inside a section it changes too
    assert merged["synthetic"]["motion"]["adherence"] == base["synthetic"]["motion"]["adherence"]
    assert merged["bayes"] == base["bayes"]

    def leaves(node, prefix=()):
        for key, value in node.items():
            if isinstance(value, dict):
                yield from leaves(value, (*prefix, key))
            else:
                yield (*prefix, key), value

    base_leaves = dict(leaves(base))
    repeated = [k for k, v in leaves(overlay) if base_leaves.get(k) == v]
    assert not repeated, f"test.yaml repeats config.yaml's values at {repeated}"


@pytest.mark.parametrize(
    "path,value,fragment",
    [
        (
            ("synthetic", "hrc", "within_subject_correlation"),
            3,
            "synthetic.hrc.within_subject_correlation",
        ),
        (("seed",), "abc", "'seed'"),
        (("analysis", "alpha"), 0.9, "analysis.alpha"),
        (("input", "hrc"), "real", "input.hrc"),
    ],
)
def test_bad_values_name_the_key(good, path, value, fragment):
    bad = copy.deepcopy(good)
    node = bad
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(InputError) as err:
        config.validate(bad, "my.yaml")
    assert str(err.value).startswith("my.yaml: key ") and fragment in str(err.value)
    assert "expected" in str(err.value)


def test_unknown_key_is_named(good):
    bad = copy.deepcopy(good)
    bad["analysis"]["alhpa"] = 0.05
    with pytest.raises(InputError, match="alhpa"):
        config.validate(bad, "my.yaml")


def test_the_thesis_overlay_over_the_default_selects_the_thesis_budget_from_the_box(root):
    merged = config.load(root / "config" / "config.yaml", root / "config" / "thesis_profile.yaml")
    section = merged["chapter4"]
    assert section["profiles"][section["profile"]]["population"] == 200
    assert section["start"] is None  # fitted from the search box, as the thesis did
    assert section["recovery"]["profile"] == "thesis"  # the recovery fits with the same GA


def test_an_undefined_ga_profile_is_named(good):
    bad = copy.deepcopy(good)
    bad["chapter4"]["profile"] = "thesis-like"
    with pytest.raises(InputError, match="'chapter4.profile': 'thesis-like' is not defined"):
        config.validate(bad, "my.yaml")


def test_closed_loop_input_with_other_participants_than_its_questionnaires_is_named(good):
    bad = copy.deepcopy(good)
    bad["input"]["hrc"] = "closed_loop"
    config.validate(bad, "my.yaml")  # 40 sessions' people, 40 questionnaires each
    bad["closed_loop"]["participants"] = 4
    with pytest.raises(InputError, match=r"'closed_loop.participants': 4 .*n_participants \(40\)"):
        config.validate(bad, "my.yaml")


def test_the_conda_environment_installs_the_lock_on_the_projects_python(root):
    """pipeline/envs/pipeline.yaml (for --software-deployment-method conda) cannot be built
    here (conda-forge is not reachable); it must at least install exactly the lock's pins,
    on the Python the project declares."""
    env = yaml.safe_load((root / "pipeline" / "envs" / "pipeline.yaml").read_text())
    pip = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    lock = (root / "pipeline" / "envs" / pip[0].removeprefix("-r ").strip()).resolve()
    assert lock == (root / "requirements.lock").resolve() and lock.exists()
    python = next(d for d in env["dependencies"] if isinstance(d, str) and d.startswith("python="))
    project = (root / "pyproject.toml").read_text()
    assert f'requires-python = ">={python.split("=")[1]}' in project


@pytest.mark.parametrize(
    "text, message",
    [
        ("seed: 1\nseed: 2\n", "line 2, column 1: key 'seed' given twice (first on line 1)"),
        ("bayes:\n  runs: 1\n  runs: 2\n", "line 3, column 3: key 'runs' given twice"),
        ("seed: [1, 2\nfoo: 1\n", "line 2, column 4: expected ',' or ']'"),
        ("- seed\n", "holds a list; expected a YAML mapping of keys"),
    ],
)
def test_an_overlay_that_is_not_one_mapping_is_named_with_its_line(root, tmp_path, text, message):
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text(text)
    with pytest.raises(InputError) as error:
        config.load(root / "config" / "config.yaml", overlay)
    assert str(error.value).startswith(f"{overlay}: ") and message in str(error.value)


def test_a_directory_given_as_a_config_file(tmp_path):
    with pytest.raises(InputError, match="is a directory; expected a YAML config file"):
        config.read_yaml(tmp_path)


def test_real_hrc_input_without_its_questionnaire_says_what_it_needs(root, tmp_path):
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text("input:\n  hrc: {characters: data/hrc_characters.csv}\n")
    with pytest.raises(InputError) as error:
        config.load(root / "config" / "config.yaml", overlay)
    message = str(error.value)
    assert "key 'input.hrc'" in message
    assert "{characters: <path>, questionnaire: <path>} (both keys)" in message
