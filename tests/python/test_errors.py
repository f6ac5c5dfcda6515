"""Bad input raises ergopop.StudyError with the program's message (what ``ergopop`` prints after
"ergopop: error: " when it exits 2), and its file, line and column."""

import pytest

from conftest import cli, source


def program_error(*args):
    code, out, err = cli(*args, check=False)
    assert code == 2 and out == b""
    prefix = "ergopop: error: "
    assert err.startswith(prefix)
    return err[len(prefix):].rstrip("\n")


def test_a_bad_study_file_names_file_line_and_column(ergopop, tmp_path):
    with open(source("studies", "drilling.yaml"), encoding="utf-8") as f:
        text = f.read()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("workers: ", "wrokers: ", 1), encoding="utf-8")
    message = program_error("run", str(bad), "--quiet")
    with pytest.raises(ergopop.StudyError) as raised:
        ergopop.run(str(bad))
    error = raised.value
    assert str(error) == message
    assert isinstance(error, ValueError)
    line = next(i for i, row in enumerate(bad.read_text().splitlines(), 1) if row.startswith("wrokers"))
    assert (error.file, error.line, error.column) == (str(bad), line, 1)
    assert message.startswith(f"{bad}:{line}:1: ")


def test_an_unknown_study_name_gives_the_programs_message(ergopop):
    message = program_error("run", "no_such_study", "--quiet")
    with pytest.raises(ergopop.StudyError) as raised:
        ergopop.load_study("no_such_study")
    assert str(raised.value) == message
    assert raised.value.line is None
    assert "drilling" in message  # it lists the built-in names


def test_a_bad_value_in_a_dict_study_points_into_its_yaml(ergopop):
    import yaml

    with open(source("studies", "drilling.yaml"), encoding="utf-8") as f:
        study = yaml.safe_load(f)
    study["seed"] = -1
    with pytest.raises(ergopop.StudyError) as raised:
        ergopop.load_study(study, source="my_study")
    error = raised.value
    assert error.file == "my_study"
    assert ergopop.study_yaml(study).splitlines()[error.line - 1].startswith("seed: -1")
    with pytest.raises(TypeError, match="not a study value"):
        ergopop.load_study({"name": object()})


def test_argument_ranges_are_the_programs(ergopop):
    with pytest.raises(ergopop.StudyError, match=r"workers: expected a whole number in \[1, 10000000000\]"):
        ergopop.run("drilling", workers=0)
    with pytest.raises(ergopop.StudyError, match="no validation section"):
        ergopop.validate("drilling")
    with pytest.raises(ergopop.StudyError, match=r"stature: expected a number in \[0.5, "):
        ergopop.body(stature_m=9.0)


def test_a_study_too_large_is_refused_before_it_runs(ergopop):
    message = program_error("run", "drilling_work_rest", "--workers", "10000000000", "--quiet")
    with pytest.raises(ergopop.StudyError) as raised:
        ergopop.run("drilling_work_rest", workers=10_000_000_000)
    assert str(raised.value) == message
