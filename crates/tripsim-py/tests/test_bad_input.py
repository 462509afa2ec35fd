"""Input that would hang, abort or mislead the interpreter is refused with a clear error
before any work: the command line's workload and sweep bounds, a forward-only
Simulator.advance that answers Ctrl-C, use from another thread, a missing scenario file."""

import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import tripsim


def distributed(element_length="100 m"):
    s = tripsim.Scenario.default()
    s.set("model.kind", "distributed")
    s.set("model.element_length", element_length)
    return s


def python(code, timeout=120):
    """Run `code` in a fresh interpreter (a hang is a failure, not a stuck suite)."""
    p = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_advance_refuses_a_time_that_is_not_finite():
    """Unchecked, advance(nan) would never return: every comparison with NaN is false."""
    out = python(
        """
        import math, tripsim
        for kind in ["two-mass", "distributed"]:
            s = tripsim.Scenario.default()
            if kind == "distributed":
                s.set("model.kind", "distributed").set("model.element_length", "100 m")
            sim = tripsim.Simulator(s)
            for v in [math.nan, math.inf, -math.inf]:
                try:
                    sim.advance(v)
                except ValueError as e:
                    print(kind, e)
                else:
                    print(kind, "accepted", v)
            assert sim.time_s == 0.0
        """,
        timeout=60,
    )
    lines = out.splitlines()
    assert len(lines) == 6, out
    for line, v in zip(lines, ["NaN", "inf", "-inf"] * 2):
        assert line.endswith(f"until_s: must be a finite time in s, got {v}"), out


@pytest.mark.parametrize("kind", ["two-mass", "distributed"])
def test_advance_only_goes_forward(kind):
    """Unchecked, 20 -> 10 -> -1 would be accepted and time_s go back with it."""
    s = tripsim.Scenario.default() if kind == "two-mass" else distributed()
    sim = tripsim.Simulator(s)
    sim.advance(20.0)
    reached = sim.time_s
    assert reached == pytest.approx(20.0, abs=0.01)
    for earlier in [10.0, -1.0]:
        with pytest.raises(ValueError, match="is before the time reached") as e:
            sim.advance(earlier)
        message = str(e.value)
        assert f"until_s: {earlier:g} s is before the time reached, " in message, message
        # The time reached as the library prints it (four significant digits): the
        # distributed string's Courant step need not divide 20 s.
        printed = float(message.split("the time reached, ")[1].split(" s")[0])
        assert printed == pytest.approx(reached, rel=1e-3), message
        assert sim.time_s == reached
    # The time reached again is no change, and the run goes on from there.
    state = sim.state()
    sim.advance(20.0)
    assert sim.state()["hook_load_N"] == state["hook_load_N"]
    sim.advance(21.0)
    assert sim.time_s == pytest.approx(21.0, abs=0.01)


def test_advance_past_the_time_bound_is_refused_unless_allow_long():
    """advance(1e12) ran on for ever; the bound is the command line's (10 min): the
    paper's two-mass run costs 0.036306 s of wall time per 60 s simulated, so 1e12 s is
    about 19 years."""
    sim = tripsim.Simulator(tripsim.Scenario.default())
    started = time.monotonic()
    with pytest.raises(ValueError) as e:
        sim.advance(1e12)
    assert time.monotonic() - started < 1.0
    message = str(e.value)
    assert message.startswith("until_s: 1e12 s would take about "), message
    assert "about 19 years" in message, message
    assert message.endswith("; pass allow_long=True to run it anyway"), message
    assert sim.time_s == 0.0


def interrupt_after(seconds):
    """SIGINT to this process after `seconds`, as Ctrl-C sends it."""
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_ctrl_c_stops_advance_and_it_can_go_on():
    """With allow_long=True the time bound is lifted; Ctrl-C (SIGINT) stops the advance
    between chunks with KeyboardInterrupt, at a time the simulator can go on from."""
    sim = tripsim.Simulator(distributed("10 m"))
    timer = interrupt_after(0.5)
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.advance(1e12, allow_long=True)
    finally:
        timer.cancel()
    assert time.monotonic() - started < 5.0
    reached = sim.time_s
    assert 0.0 < reached < 1e12
    sim.advance(reached + 0.5)
    assert sim.time_s == pytest.approx(reached + 0.5, abs=0.01)


def test_a_simulator_works_from_another_thread():
    """A class bound to its thread would raise PanicException (a BaseException) with a
    backtrace there; the Simulator runs there, and gives the numbers it gives at home."""
    home = tripsim.Simulator(tripsim.Scenario.default())
    home.advance(5.0)
    sim = tripsim.Simulator(tripsim.Scenario.default())
    seen = {}

    def work():
        try:
            sim.advance(5.0)
            seen["state"] = sim.state()
        except BaseException as e:  # noqa: BLE001 - the test reports what was raised
            seen["error"] = e

    t = threading.Thread(target=work)
    t.start()
    t.join()
    assert "error" not in seen, repr(seen.get("error"))
    assert seen["state"] == home.state()
    # Back on this thread it carries on.
    sim.advance(6.0)
    assert sim.time_s == 6.0


def test_a_call_while_another_thread_advances_is_a_runtime_error():
    sim = tripsim.Simulator(distributed("10 m"))
    errors = []

    # Long enough to be still running after 0.2 s on a fast machine (about 2 s of work:
    # 1000 s simulated at 10 m elements, about 2 ms of wall time per simulated second).
    def work():
        sim.advance(1000.0)

    t = threading.Thread(target=work)
    t.start()
    try:
        time.sleep(0.2)
        if t.is_alive():
            with pytest.raises(RuntimeError, match="borrow"):
                sim.time_s
        else:
            errors.append("the advance ended within 0.2 s")
    finally:
        t.join()
    assert not errors, errors
    assert sim.time_s == pytest.approx(1000.0, abs=0.01)


def test_runs_past_the_bounds_are_refused_as_the_cli_refuses_them(cli):
    long = tripsim.Scenario.default().set("solver.duration", "1e9 s")
    long.set("solver.output_interval", "1000 s")
    with pytest.raises(ValueError) as e:
        tripsim.run(long)
    message = str(e.value)
    assert message.startswith("solver.duration: 1e9 s would take about 1e6 output rows"), message
    assert message.endswith("; pass allow_long=True to run it anyway")
    p = cli("run", "--set", "solver.duration=1e9 s", "--set", "solver.output_interval=1000 s", check=False)
    assert message.split("; ")[0] in p.stderr, p.stderr

    # The memory bound holds with allow_long=True: 6e10 rows of 170 bytes, 10 TB.
    fine = tripsim.Scenario.default().set("solver.output_interval", "1e-9 s")
    for allow in [False, True]:
        with pytest.raises(ValueError) as e:
            tripsim.run(fine, allow_long=allow)
        message = str(e.value)
        assert message.startswith(
            "solver.output_interval: 1e-9 s would need about 10 TB of memory for 6e10 output rows"
        ), message
        assert message.endswith("allow_long=True lifts the time bound, never the memory bound")
    p = cli("run", "--allow-long", "--set", "solver.output_interval=1e-9 s", check=False)
    assert p.returncode == 1
    assert message.split("; ")[0] in p.stderr, p.stderr

    case = {"case": 0, "overrides": ["solver.output_interval=1e-9 s"]}
    with pytest.raises(ValueError, match="never the memory bound"):
        tripsim.run_case(tripsim.Scenario.default(), case, allow_long=True)
    with pytest.raises(ValueError, match="would need about 940 TB of memory for 4.35e12 bit depths"):
        tripsim.envelope(tripsim.Scenario.default(), step=1e-9, allow_long=True)


def test_huge_sweeps_are_refused_before_any_case_is_made():
    """Unchecked, a count of 1e9 would abort the interpreter allocating 24 GB and
    18446744073709551615 raise PanicException (capacity overflow)."""
    key = "damping.loss_factor=0.005:0.01"
    for count in ["1000000000", "18446744073709551615", "10000000"]:
        started = time.monotonic()
        with pytest.raises(ValueError) as e:
            tripsim.sweep_cases([f"{key}:{count}"])
        assert time.monotonic() - started < 1.0
        assert str(e.value) == (
            f"--vary {key}:{count}: count {count} is past the limit of 1000000 cases of a sweep"
        )
    with pytest.raises(ValueError, match="the list has 1000001 values, past the limit"):
        tripsim.sweep_cases(["mud.density=" + ",".join(["1200"] * 1_000_001)])
    with pytest.raises(ValueError, match="the grid has 1000 x 1001 cases, past the limit"):
        tripsim.sweep_cases([f"{key}:1000", "mud.density=1200:1300:1001"])
    with pytest.raises(ValueError, match=r"--samples: must be 1 to 1000000 .*got 1000000000"):
        tripsim.sweep_cases([f"{key}"], samples=1_000_000_000)


def test_a_missing_scenario_file_is_named(tmp_path):
    """A missing path is not read as TOML text (which would report invalid TOML)."""
    for given in ["/nonexistent/x.toml", pathlib.Path("/nonexistent/x.toml"), "no-such-case"]:
        with pytest.raises(FileNotFoundError) as e:
            tripsim.Scenario.from_toml(given)
        assert e.value.filename == str(given)
        assert str(given) in str(e.value)
        assert "cannot read scenario" in str(e.value)
    # A folder is not a scenario either (an OSError naming it).
    with pytest.raises(OSError) as e:
        tripsim.Scenario.from_toml(str(tmp_path) + "/")
    assert e.value.filename == str(tmp_path) + "/"
    # TOML text is still text.
    with pytest.raises(tripsim.ScenarioError):
        tripsim.Scenario.from_toml("[well]\ndepth = -3\n")
    text = tripsim.Scenario.default().text
    assert tripsim.Scenario.from_toml(text).text == text
