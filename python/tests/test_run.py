"""Runs: errors as the CLI gives them, pickling, pandas, threads in parallel."""

import pickle
import threading
import time

import numpy as np
import pytest

import quadrant


def test_spec_errors_carry_the_cli_message(cli):
    ship = quadrant.Ship.bundled("tanker")
    message = cli.error("run", "--condition", "csrs", "--maneuver", "zigzag:20/20:nowhere")
    with pytest.raises(quadrant.SpecError) as raised:
        quadrant.run(ship, "csrs", "zigzag:20/20:nowhere")
    # Clap wraps the parser's message: "invalid value ... for '--maneuver <SPEC>': MESSAGE (see --help)".
    assert f": {raised.value} (see --help)" in message, (message, str(raised.value))
    message = cli.error("run", "--condition", "xyz", "--maneuver", "turning:35")
    with pytest.raises(quadrant.SpecError) as raised:
        quadrant.run(ship, "xyz", "turning:35")
    # Clap wraps the parser's message: "invalid value ... for '--maneuver <SPEC>': MESSAGE (see --help)".
    assert f": {raised.value} (see --help)" in message, (message, str(raised.value))


def test_simulation_errors_carry_the_cli_message(cli):
    ship = quadrant.Ship.bundled("tanker")
    message = cli.error("run", "--condition", "csrs", "--maneuver", "turning:80")
    with pytest.raises(quadrant.SimulationError) as raised:
        quadrant.run(ship, "csrs", "turning:80")
    assert str(raised.value) == message
    message = cli.error("run", "--condition", "csrs", "--maneuver", "crashback:0",
                        "--speed-kn", "0")
    with pytest.raises(quadrant.SimulationError) as raised:
        quadrant.run(ship, "csrs", "crashback:0", speed_kn=0.0)
    assert str(raised.value) == message
    with pytest.raises(quadrant.SpecError, match="speed_kn=99"):
        quadrant.run(ship, "csrs", "turning:35", speed_kn=99.0)


def test_run_pickles_to_the_same_history():
    run = quadrant.run(quadrant.Ship.bundled("tanker"), "cprs", "zigzag:10/10", speed_kn=12.0)
    back = pickle.loads(pickle.dumps(run))
    assert back.characteristics == run.characteristics
    assert back.ship == run.ship
    for name, column in run.history.items():
        np.testing.assert_array_equal(back.history[name], column, err_msg=name)


def test_to_pandas_has_the_history_columns():
    pandas = pytest.importorskip("pandas")
    run = quadrant.run(quadrant.Ship.bundled("tanker"), "csrs", "turning:35")
    frame = run.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(run.history)
    np.testing.assert_array_equal(frame["psi_deg"].to_numpy(), run.history["psi_deg"])


def _turn(ship):
    return quadrant.run(ship, "csrs", "turning:35", duration_s=100000.0)


def test_two_runs_overlap_in_time():
    """Two threads are inside the simulation at once (a held GIL would serialize them),
    whatever the number of free cores."""
    ship = quadrant.Ship.bundled("tanker")
    spans = []
    barrier = threading.Barrier(2)

    def job():
        barrier.wait()
        start = time.perf_counter()
        _turn(ship)
        spans.append((start, time.perf_counter()))

    threads = [threading.Thread(target=job) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0), spans


def test_the_gil_is_released_while_simulating():
    """A Python thread keeps running while a run simulates: no gap in its ticks as long
    as the run (which a held GIL would cause)."""
    ship = quadrant.Ship.bundled("tanker")
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.01)
    start = time.perf_counter()
    quadrant.run(ship, "csrs", "turning:35", duration_s=20000.0)
    end = time.perf_counter()
    stop.set()
    thread.join()
    during = [t for t in ticks if start <= t <= end]
    gaps = np.diff([start] + during + [end])
    assert len(during) > 100
    assert gaps.max() < 0.5 * (end - start), (gaps.max(), end - start)
