"""The package gives the command line's numbers: validate, run --json, run --csv."""

import csv
import io
import math

import numpy as np
import pytest

import quadrant


def test_validate_equals_cli_json(cli):
    assert quadrant.validate() == cli.json("validate", "--json")


def test_validate_reproduces_the_paper_within_its_tolerance():
    report = quadrant.validate()
    # The tanker's Table 4 and 5 rows are reproduced; the medians are small percents.
    assert report["table4"]["rows"] and report["table5"]["rows"]
    assert 0.0 <= report["table4"]["median_abs_err_pct"] < 10.0


@pytest.mark.parametrize(
    "condition, maneuver, speed",
    [
        ("csrs", "zigzag:20/20", None),
        ("cprs", "turning:-35", None),
        ("cprm", "zigzag:10/10:port", 10.0),
        ("csrs", "crashback:0", None),
    ],
)
def test_characteristics_equal_run_json(cli, condition, maneuver, speed):
    args = ["run", "--condition", condition, "--maneuver", maneuver, "--json"]
    if speed is not None:
        args += ["--speed-kn", str(speed)]
    expected = cli.json(*args)
    run = quadrant.run(quadrant.Ship.bundled("tanker"), condition, maneuver, speed_kn=speed)
    assert run.characteristics == expected


def test_fixed_duration_equals_cli(cli):
    expected = cli.json(
        "run", "--condition", "csrs", "--maneuver", "turning:20", "--duration", "300", "--json"
    )
    run = quadrant.run(quadrant.Ship.bundled("tanker"), "csrs", "turning:20", duration_s=300.0)
    assert run.characteristics == expected
    assert run.history["t_s"][-1] == pytest.approx(300.0)


def _csv_columns(text):
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {
        name: np.array([float(r[i]) if r[i] else math.nan for r in body])
        for i, name in enumerate(header)
    }


def _assert_same_columns(arrays, expected):
    assert list(arrays) == list(expected)
    for name, column in expected.items():
        np.testing.assert_array_equal(arrays[name], column, err_msg=name)


def test_history_equals_cli_csv(cli):
    text = cli.run(
        "run", "--condition", "csrs", "--maneuver", "zigzag:20/20", "--csv", "-"
    ).stdout
    run = quadrant.run(quadrant.Ship.bundled("tanker"), "csrs", "zigzag:20/20")
    expected = _csv_columns(text)
    _assert_same_columns(run.history, expected)
    for name in ("t_s", "x0_m", "y0_m", "psi_deg", "u_m_s", "v_m_s", "r_deg_s",
                 "delta_deg", "n_rpm", "X_R_kN", "Y_R_kN", "N_R_kNm", "pivot_x_m"):
        assert name in run.history
    assert len(run.history["t_s"]) > 50


def test_sample_equals_cli_sample_s(cli):
    text = cli.run(
        "run", "--condition", "cprs", "--maneuver", "turning:35", "--csv", "-",
        "--sample-s", "5",
    ).stdout
    run = quadrant.run(quadrant.Ship.bundled("tanker"), "cprs", "turning:35")
    _assert_same_columns(run.sample(5.0), _csv_columns(text))
    no_events = run.sample(5.0, events=False)
    np.testing.assert_allclose(np.diff(no_events["t_s"]), 5.0)
