"""One spelling per quantity: every key of every output, of the command line and of the
package, follows the one convention (docs/guide.md, "Outputs"; `tripsim::units::output_key`):
lowercase snake-case words, a quantity with a unit ending in its SI unit's symbol as the
unit is written (`_m`, `_s`, `_m_s`, `_kg_m3`, `_N`, `_N_m`, `_Pa`, `_Pa_s`, `_J`, `_W`,
`_Hz`), so that capitals appear only in unit symbols."""

import json
import re

import pandas as pd
import pyarrow.parquet as pq

import tripsim
from conftest import ROOT

SYMBOLS = {"N", "Pa", "J", "W", "Hz"}
WORD = re.compile(r"^[a-z0-9]+$")


def breaks_the_convention(key):
    """Why `key` breaks the convention, or None. A key path (`mud.density`, a sweep's
    `distributed.force.peak_force_N`) is checked part by part."""
    for part in key.split("."):
        for token in part.split("_"):
            if token in SYMBOLS:
                continue
            if token.lower() in {s.lower() for s in SYMBOLS}:
                return f"unit {token!r} spelt in lower case"
            if not WORD.match(token):
                return f"word {token!r} not lower-case snake case"
    return None


def keys_of(value):
    """Every key of a JSON-like value, nested ones too."""
    if isinstance(value, dict):
        out = set(value)
        for v in value.values():
            out |= keys_of(v)
        return out
    if isinstance(value, list):
        out = set()
        for v in value:
            out |= keys_of(v)
        return out
    return set()


def test_the_rule_itself():
    for good in ["peak_hook_load_N", "max_swab_Pa", "emw_kg_m3", "mud.density_si", "r600",
                 "damping_N_s_m", "drawworks_power_W", "mode_1_0.2341_Hz"]:
        assert breaks_the_convention(good) is None, good
    for bad in ["peak_hook_load_n", "max_swab_pressure_pa", "energy_j", "drawworks_power_w",
                "F_5m_N", "natural_frequencies_hz"]:
        assert breaks_the_convention(bad), bad


def test_every_output_key_follows_the_convention(cli):
    trip_out = str(ROOT / "examples/trip-out-4500m.toml")
    cli("run", "--format", "both", "--out", "run")
    cli("run", "--set", "model.kind=distributed", "--set", "model.element_length=500 m",
        "--set", "solver.duration=2 s", "--format", "both", "--out", "drun")
    cli("trip", trip_out, "--set", "trip.to=4444 m", "--format", "both", "--out", "trip")
    cli("sweep", "--vary", "damping.loss_factor=0.005:0.01:2", "--out", "sweep")
    short = ["--set", "trip.to=4444 m", "--set", "model.kind=coarse",
             "--set", "damping.viscous_coefficient=0 N s/m"]
    cli("sweep", trip_out, *short, "--vary", "trip.speed=0.5,0.7", "--out", "sweep-trip")
    cli("envelope", "--out", "env")
    cli("modes", "--count", "2", "--out", "modes")
    d = cli.dir
    found = {}

    def add(where, keys):
        found[where] = set(keys)

    for folder in ["run", "drun", "trip"]:
        add(f"{folder}/summary.json", keys_of(json.loads((d / folder / "summary.json").read_text())))
    for f in ["run/trace.csv", "drun/trace.csv", "drun/string_force.csv", "trip/trace.csv",
              "trip/stands.csv", "sweep/sweep.csv", "sweep-trip/sweep.csv", "env/envelope.csv",
              "modes/modes.csv"]:
        add(f, pd.read_csv(d / f, nrows=0).columns)
    for f in ["run/trace.parquet", "drun/string_force.parquet", "trip/trace.parquet",
              "trip/stands.parquet", "sweep/sweep.parquet", "sweep-trip/sweep.parquet"]:
        add(f, pq.read_schema(d / f).names)
    for cmd in [["check", "--json"], ["swab", "--speed", "0.5", "--json"],
                ["envelope", "--json", "--out", "env2"], ["modes", "--count", "2", "--json", "--out", "m2"],
                ["check", trip_out, "--json"]]:
        add(" ".join(cmd), keys_of(cli.json(*cmd)))
    # The package.
    s = tripsim.Scenario.default()
    r = tripsim.run(s)
    add("run().summary", keys_of(r.summary))
    add("run().trace", r.trace)
    add("run().to_pandas()", r.to_pandas().columns)
    t = tripsim.trip(tripsim.Scenario.from_toml(trip_out).set("trip.to", "4444 m"))
    add("trip().stands", t.stands.columns)
    add("trip().summary", keys_of(t.summary))
    add("trip().trace", t.trace)
    add("check()", keys_of(s.check()))
    add("swab()", keys_of(tripsim.swab(s, 0.5)))
    add("envelope()", keys_of(tripsim.envelope(s, "100 m")))
    add("modes()", keys_of(tripsim.modes(s, count=2)))
    add("run_case()", tripsim.run_case(s, tripsim.sweep_cases(["damping.loss_factor=0.005,0.01"])[0]))
    short_trip = (tripsim.Scenario.from_toml(trip_out).set("damping.viscous_coefficient", "0 N s/m")
                  .set("trip.to", "4444 m").set("model.kind", "coarse"))
    add("sweep() of a trip", tripsim.sweep(short_trip, ["trip.speed=0.5,0.7"]).columns)
    add("run_case() of a trip", tripsim.run_case(short_trip, tripsim.sweep_cases(["trip.speed=0.5,0.7"])[0]))
    sim = tripsim.Simulator(s)
    sim.advance(1.0)
    add("Simulator.state()", sim.state())
    assert all(found.values()), [w for w, k in found.items() if not k]
    broken = sorted(
        f"{where}: {key} ({why})"
        for where, keys in found.items()
        for key in keys
        if (why := breaks_the_convention(key))
    )
    assert not broken, "\n".join(broken)
    # One spelling per quantity: the same quantity has the same name in every output.
    assert "peak_hook_load_N" in found["sweep/sweep.csv"] & found["run().summary"] & found["run/summary.json"]
    assert found["run().summary"] <= found["run/summary.json"]
    assert set(found["trip().stands"]) == set(found["trip/stands.csv"]) == set(found["trip/stands.parquet"])
    assert found["run_case()"] == found["sweep/sweep.csv"]
    # A trip sweep's rows: the command line's columns, its quantities named as the trip's.
    assert set(found["sweep() of a trip"]) == found["sweep-trip/sweep.csv"] == found["sweep-trip/sweep.parquet"]
    assert found["run_case() of a trip"] == found["sweep-trip/sweep.csv"]
    assert {"peak_hook_load_N", "max_swab_Pa", "min_pore_margin_Pa"} <= found["sweep-trip/sweep.csv"] & found["trip/stands.csv"]
    assert {"total_time_s", "ton_miles"} <= found["sweep-trip/sweep.csv"] & found["trip().summary"]
