"""One person from Python against the program's own commands: body, torques (a posture file, a motion
file, arrays), strength and the MET regression."""

import json

import numpy
import pytest

from conftest import cli, source

POSTURE = source("tests", "app", "data", "drilling_posture.yaml")


def test_body_is_the_programs(ergopop):
    _, out, _ = cli("body", "--stature", "1.7", "--mass", "70", "--posture", POSTURE, "--format", "json")
    assert ergopop.body(1.7, 70, posture=POSTURE) == json.loads(out)


def test_torques_of_a_posture(ergopop):
    tau = ergopop.torques(POSTURE)
    assert tau.shape == (28,)
    # README's `ergopop body --posture` example: right shoulder flexion 21.6821 N·m, right elbow 6.0433 N·m
    # (joints 9 and 12 of Table 1).
    assert tau[8] == pytest.approx(21.6821, abs=5e-5)
    assert tau[11] == pytest.approx(6.0433, abs=5e-5)


def test_torques_of_a_motion_file(ergopop):
    clip = source("studies", "clips", "drilling_move.csv")
    _, out, _ = cli("torques", clip, "--format", "json", "--angles")
    expected = json.loads(out)
    by_file = ergopop.torques(clip)
    assert by_file["torque_nm"].shape == (len(expected["frames"]), 28)
    assert numpy.array_equal(by_file["torque_nm"], numpy.array([f["torque_nm"] for f in expected["frames"]]))
    assert by_file["joints"] == expected["joints"]


def test_torques_of_angle_arrays_are_the_programs_on_the_same_angles_as_a_csv_file(ergopop, tmp_path):
    """Arrays we write (a trunk bend and an arm raise over 2 s at 50 Hz) against ``ergopop torques`` on a
    CSV file of the same angles (the file's reader, a second route to the clip)."""
    joints = ergopop.torques(source("studies", "clips", "drilling_move.csv"))["joints"]
    times = numpy.arange(101) / 50.0
    angles = numpy.zeros((len(times), 28))
    angles[:, joints.index("lumbar_flexion")] = 30.0 * numpy.sin(numpy.pi * times / 2.0)
    angles[:, joints.index("right_shoulder_flexion")] = 90.0 * times / 2.0
    csv = tmp_path / "bend.csv"
    rows = ["time_s," + ",".join(joints)]
    rows += [",".join(repr(float(v)) for v in (t, *a)) for t, a in zip(times, angles)]
    csv.write_text("\n".join(rows) + "\n")
    _, out, _ = cli("torques", str(csv), "--format", "json")
    expected = numpy.array([f["torque_nm"] for f in json.loads(out)["frames"]])
    by_array = ergopop.torques(angles, times)
    assert by_array["torque_nm"] == pytest.approx(expected, rel=1e-12, abs=1e-9)
    assert numpy.abs(expected).max() > 10.0  # the motion loads the trunk
    with pytest.raises(ergopop.StudyError, match="strictly increasing"):
        ergopop.torques(angles, times[::-1])
    with pytest.raises(ergopop.StudyError, match="shape"):
        ergopop.torques(numpy.zeros((20, 3)), numpy.arange(20.0))


def test_strength_and_met_regression_are_the_programs(ergopop):
    _, out, _ = cli("strength", "--sex", "female", "--age", "50", "--stature", "1.65", "--mass", "62",
                    "--format", "json")
    assert ergopop.strength("female", 50, 1.65, 62) == json.loads(out)
    _, out, _ = cli("met-regression", "--format", "json")
    regression = ergopop.met_regression()
    assert regression == json.loads(out)
