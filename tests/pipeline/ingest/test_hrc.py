"""Malformed HRC CSVs stop with one clear message naming file, column and rows."""

import pandas as pd
import pytest

from pipeline.errors import InputError
from pipeline.ingest.hrc import HRC_CHARACTERS_SCHEMA, QUESTIONNAIRE_SCHEMA, read_validated


def _write(tmp_path, frame, name):
    path = tmp_path / name
    frame.to_csv(path, index=False)
    return path


def test_valid_files_pass(tmp_path, cohort):
    characters, questionnaire = cohort
    assert len(read_validated(_write(tmp_path, characters, "c.csv"), HRC_CHARACTERS_SCHEMA)) == len(
        characters
    )
    read_validated(_write(tmp_path, questionnaire, "q.csv"), QUESTIONNAIRE_SCHEMA)


def test_wrong_column(tmp_path, cohort):
    path = _write(tmp_path, cohort[1].rename(columns={"score": "rating"}), "q.csv")
    with pytest.raises(InputError) as err:
        read_validated(path, QUESTIONNAIRE_SCHEMA)
    message = str(err.value)
    assert (
        str(path) in message
        and "missing ['score']" in message
        and "unexpected ['rating']" in message
    )


def test_likert_value_out_of_scale(tmp_path, cohort):
    frame = cohort[1].copy()
    frame.loc[[4, 17], "score"] = 7
    path = _write(tmp_path, frame, "q.csv")
    with pytest.raises(InputError) as err:
        read_validated(path, QUESTIONNAIRE_SCHEMA)
    message = str(err.value)
    assert message.count("\n") == 0  # one problem, one line
    assert str(path) in message and "column 'score'" in message
    assert "rows 5, 18 (file lines 6, 19)" in message and "1 to 5" in message and "7" in message


def test_duplicate_participant_rows(tmp_path, cohort):
    frame = pd.concat([cohort[0], cohort[0].iloc[[10]]], ignore_index=True)
    path = _write(tmp_path, frame, "c.csv")
    with pytest.raises(InputError) as err:
        read_validated(path, HRC_CHARACTERS_SCHEMA)
    message = str(err.value)
    assert "duplicate keys" in message and "participant" in message
    assert f"rows 11, {len(frame)}" in message


@pytest.mark.parametrize(
    "column,value,expected",
    [
        ("character", "Z", "one of"),
        ("blocks_robot", 9, "blocks_robot <= blocks_total"),
        ("time_s", "fast", "expected float64"),
        ("condition", "robot", "one of"),
        ("participant", None, "empty values"),
    ],
)
def test_bad_values_name_column_and_row(tmp_path, cohort, column, value, expected):
    frame = cohort[0].astype(object)
    frame.loc[3, column] = value
    path = _write(tmp_path, frame, "c.csv")
    with pytest.raises(InputError) as err:
        read_validated(path, HRC_CHARACTERS_SCHEMA)
    message = str(err.value)
    assert f"column {column!r}" in message and "rows 4 (file lines 5)" in message
    assert expected in message


def test_empty_file(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("")
    with pytest.raises(InputError, match="file is empty"):
        read_validated(path, HRC_CHARACTERS_SCHEMA)


def test_interview_code_outside_its_question(tmp_path, targets):
    from pipeline.ingest.hrc import INTERVIEWS_SCHEMA
    from pipeline.synthetic.interviews import simulate_interviews

    frame = simulate_interviews(targets["interviews"], 40, 0.7, seed=1)
    frame.loc[2, "code"] = "Delighted"
    path = _write(tmp_path, frame, "interviews.csv")
    with pytest.raises(InputError) as err:
        read_validated(path, INTERVIEWS_SCHEMA)
    assert "column 'code': rows 3 (file lines 4)" in str(err.value)
    assert "Delighted" in str(err.value)


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "utf-16"])
def test_spreadsheet_encodings_are_read_alike(tmp_path, cohort, encoding):
    characters, _ = cohort
    plain = read_validated(_write(tmp_path, characters, "plain.csv"), HRC_CHARACTERS_SCHEMA)
    path = tmp_path / f"{encoding}.csv"
    path.write_bytes(characters.to_csv(index=False).encode(encoding))
    pd.testing.assert_frame_equal(read_validated(path, HRC_CHARACTERS_SCHEMA), plain)


def test_a_latin1_file_is_named_with_its_line_and_the_encodings_expected(tmp_path, cohort):
    characters, _ = cohort
    text = characters.to_csv(index=False).splitlines()
    text[3] = text[3].replace(text[3].split(",")[0], "exp1_é", 1)
    path = tmp_path / "latin1.csv"
    path.write_bytes("\n".join(text).encode("latin-1"))
    expected = r"latin1\.csv: line 4, byte \d+: .* is not UTF-8; expected"
    with pytest.raises(InputError, match=expected):
        read_validated(path, HRC_CHARACTERS_SCHEMA)


def test_a_directory_in_place_of_a_file(tmp_path):
    with pytest.raises(InputError, match="is a directory; expected a file"):
        read_validated(tmp_path, HRC_CHARACTERS_SCHEMA)
