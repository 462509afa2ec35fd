"""Sweeps of trips from Python: `tripsim.sweep` and `tripsim.run_case` of a scenario with
[trip] give the trip rows of `tripsim sweep` on the same cases (the same numbers, to the
last bit), refuse a key the command does not read, and the Dask example sweeps trips."""

import os
import signal
import threading
import time

import pandas as pd
import pytest

import tripsim
from conftest import ROOT
from test_dask import load_example

FAST = ROOT / "examples/trip-out-fast.toml"
# The fast trip out's first three stands on the coarse string: tens of milliseconds a trip.
# (Scenario.set validates each value: the dashpot goes before the coarse model.)
SHORT = {
    "damping.viscous_coefficient": "0 N s/m",
    "trip.to": "4400 m",
    "model.kind": "coarse",
}
SPEEDS = "trip.speed=0.4:1.2:3"


def short_trip():
    s = tripsim.Scenario.from_toml(FAST)
    for k, v in SHORT.items():
        s = s.set(k, v)
    return s


def cli_sweep(cli, *args):
    flags = []
    for k, v in SHORT.items():
        flags += ["--set", f"{k}={v}"]
    cli("sweep", str(FAST), *flags, *args, "--out", "cli")
    return pd.read_parquet(cli.dir / "cli/sweep.parquet")


def test_sweep_of_a_trip_scenario_returns_the_trip_rows(cli):
    table = tripsim.sweep(short_trip(), [SPEEDS], threads=2)
    local = cli_sweep(cli, "--vary", SPEEDS)
    assert list(table.columns) == list(local.columns)
    assert len(table) == 3
    assert list(table["case"]) == [0, 1, 2]
    pd.testing.assert_frame_equal(
        table.astype({"case": "float64"}), local, check_exact=True
    )
    # One row per trip: the trip time falls with the speed, the fastest crosses the window.
    time = list(table["total_time_s"])
    assert time[0] > time[1] > time[2]
    assert table["violations"][0] == 0 and table["violations"][2] > 0
    assert (table["stands"] == 3).all()
    assert table.attrs["units"]["peak_hook_load_N"] == "N"
    assert table.attrs["units"]["total_time_s"] == "s"
    assert (table["error"] == "").all()
    # run_case gives the same rows, case by case.
    for case in tripsim.sweep_cases([SPEEDS]):
        row = tripsim.run_case(short_trip(), case)
        for name, value in row.items():
            assert value == table[name][case["case"]], name


def test_sweep_command_run_sweeps_the_pull():
    s = short_trip().set("model.kind", "two-mass")
    table = tripsim.sweep(s, ["mud.density=1200 kg/m3,1260 kg/m3"], command="run")
    assert len(table) == 2
    assert "max_swab_pressure_Pa" in table.columns
    assert "total_time_s" not in table.columns


@pytest.mark.parametrize(
    "scenario, vary, command, message",
    [
        (short_trip, "hoist.speed=0.3:0.7:3", None, "a trip does not read [hoist] keys"),
        (short_trip, "solver.duration=30,60", None, "a trip does not read [solver] keys"),
        (short_trip, SPEEDS, "run", "does not read [trip] keys"),
        (tripsim.Scenario.default, SPEEDS, None, "the scenario has no [trip] table"),
        (tripsim.Scenario.default, "mud.density=1200,1260", "trip", "no [trip] table to sweep"),
    ],
)
def test_a_key_the_command_does_not_read_is_refused(scenario, vary, command, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        tripsim.sweep(scenario(), [vary], command=command)
    case = tripsim.sweep_cases([vary])[0]
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        tripsim.run_case(scenario(), case, command=command)


def test_a_sweep_of_long_trips_is_refused_unless_asked():
    s = tripsim.Scenario.from_toml(ROOT / "examples/trip-out-4500m.toml")
    with pytest.raises(ValueError, match="200 cases would take about 200 trips"):
        tripsim.sweep(s, ["trip.speed=0.3:0.7:200"])


def test_a_bad_case_names_the_case_and_the_key():
    with pytest.raises(tripsim.ScenarioError) as e:
        tripsim.sweep(short_trip(), ["trip.speed=0.5,fast"])
    assert e.value.key == "trip.speed"
    assert str(e.value).startswith("case 1 (trip.speed=fast): trip.speed")


def test_dask_example_sweeps_trips(cli):
    distributed = pytest.importorskip("dask.distributed")
    example = load_example()
    local = cli_sweep(cli, "--vary", SPEEDS)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        table = example.sweep(client, short_trip(), [SPEEDS], out=cli.dir / "dask")
    gathered = pd.read_parquet(cli.dir / "dask/part-0.parquet")
    pd.testing.assert_frame_equal(gathered[local.columns], local, check_exact=True)
    assert list(table["total_time_s"]) == list(local["total_time_s"])
    assert len(gathered) == 3


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_ctrl_c_stops_a_sweep_after_the_cases_being_run():
    """A sweep of 6 trips (the trip-out example's first 11 stands on the 10 m string) on
    two threads is stopped by SIGINT, as Ctrl-C sends it, with KeyboardInterrupt once the
    two trips being run end: within about the time of a sweep of 2 such trips on two
    threads, where the whole sweep takes three times that."""
    s = tripsim.Scenario.from_toml(ROOT / "examples/trip-out-4500m.toml").set("trip.to", "4200 m")
    started = time.monotonic()
    assert len(tripsim.sweep(s, ["trip.speed=0.7,0.7"], threads=2)) == 2
    pair = time.monotonic() - started
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            tripsim.sweep(s, ["trip.speed=0.7,0.7,0.7,0.7,0.7,0.7"], threads=2)
    finally:
        timer.cancel()
    elapsed = time.monotonic() - started
    assert elapsed < 1.5 * pair + 1.0, (elapsed, pair)
