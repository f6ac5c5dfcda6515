"""examples/python/drilling_figure.py runs, saves its figure and prints the run's shares."""

import subprocess
import sys

from conftest import source


def test_the_drilling_example_saves_its_figure(ergopop, tmp_path):
    figure = tmp_path / "drilling.png"
    done = subprocess.run(
        [sys.executable, source("examples", "python", "drilling_figure.py"), "--workers", "4000",
         "--output", str(figure)],
        capture_output=True, text=True, check=True)
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 20_000
    for study in ("drilling", "drilling_mixed_workforce"):
        result = ergopop.run(study, workers=4000)
        for joint in ("shoulder", "elbow"):
            share = 100.0 * result["population"][joint]["fraction_not_sustaining"]
            assert f"{study} {joint}: {share:.1f} % of 4000 workers cannot sustain 180 s" in done.stdout
