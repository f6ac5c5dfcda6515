"""The module gives the program's bytes: ``ergopop.run`` / ``ergopop.validate`` against ``ergopop run`` /
``ergopop validate --format json`` of the same study and seed (the issue's reproducibility test: a held
study, a shift study, validate), and a study given as a dict gives what its file gives."""

import json

import yaml

from conftest import cli, source


def test_held_study_gives_the_programs_json_to_the_byte(ergopop):
    _, out, _ = cli("run", "drilling", "--workers", "5000", "--seed", "3", "--format", "json", "--quiet")
    result = ergopop.run("drilling", workers=5000, seed=3)
    assert result.json_text.encode() == out
    assert result == json.loads(out)
    # Thread counts never change a number.
    assert ergopop.run("drilling", workers=5000, seed=3, threads=1).json_text == result.json_text
    assert result["workers"] == 5000 and result["seed"] == 3


def test_shift_study_gives_the_programs_json_to_the_byte(ergopop):
    _, out, _ = cli("run", "assembly_line", "--workers", "400", "--format", "json", "--quiet")
    result = ergopop.run("assembly_line", workers=400)
    assert result.json_text.encode() == out


def test_validate_gives_the_programs_json_to_the_byte(ergopop):
    _, out, _ = cli("validate", "--cohorts", "200", "--seed", "5", "--format", "json", "--quiet")
    result = ergopop.validate(cohorts=200, seed=5)
    assert result.json_text.encode() == out
    assert result == json.loads(out)


def test_a_study_file_and_a_study_name_are_the_same_study(ergopop):
    by_file = ergopop.run(source("studies", "drilling.yaml"), workers=2000)
    by_name = ergopop.run("drilling", workers=2000)
    assert by_file.json_text == by_name.json_text


def test_a_dict_study_gives_what_its_file_gives(ergopop):
    path = source("studies", "drilling.yaml")
    with open(path, encoding="utf-8") as f:
        as_dict = yaml.safe_load(f)
    study = ergopop.load_study(as_dict)
    assert study.name == "drilling" and study.source == "<dict>"
    assert ergopop.run(as_dict, workers=2000).json_text == ergopop.run(path, workers=2000).json_text


def test_tables_are_the_programs_table_files(ergopop, tmp_path):
    cli("run", "drilling", "--workers", "3000", "--format", "json", "--quiet", "--output", f"{tmp_path}/")
    result = ergopop.run("drilling", workers=3000)
    assert len(result.tables) == len(list(tmp_path.iterdir()))
    for file in tmp_path.iterdir():
        table = json.loads(file.read_text())
        frame = result.tables[table["id"]]
        assert list(frame.columns) == table["columns"]
        assert frame.attrs["title"] == table["title"]
        # Cells compared as the file has them (a missing value is null in both).
        rows = [[None if cell != cell else cell for cell in row] for row in frame.astype(object).values.tolist()]
        assert rows == table["rows"]


def test_without_pandas_the_tables_are_the_files_dicts(tmp_path):
    """pandas is never required: with its import blocked, a table is the dict of its JSON file."""
    import subprocess
    import sys

    code = (
        "import sys; sys.modules['pandas'] = None\n"
        "import ergopop\n"
        "table = ergopop.run('drilling', workers=500).tables['population.shoulder']\n"
        "assert isinstance(table, dict) and table['id'] == 'population.shoulder', table\n"
        "assert len(table['rows']) > 0 and len(table['columns']) == len(table['rows'][0])\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
