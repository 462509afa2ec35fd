"""tripsim: axial dynamics of a drilling rig's topdrive and drill string while tripping.

Values are SI throughout; every key is spelt as in the command line's files, the
quantity and its SI unit's symbol (``peak_hook_load_N``, ``max_swab_pressure_Pa``).

    import tripsim
    s = tripsim.Scenario.default().set("mud.density", "11 ppg")
    r = tripsim.run(s)
    r.summary["peak_hook_load_N"], r.trace["hook_load_N"]
    t = tripsim.trip(tripsim.Scenario.from_toml("examples/trip-out-4500m.toml"))
    t.stands["peak_hook_load_N"], t.verdict
    table = tripsim.sweep(trip_scenario, ["trip.speed=0.3:0.7:3"])  # one row per trip
"""

from ._tripsim import (
    Result,
    Scenario,
    ScenarioError,
    SimulationError,
    Simulator,
    TripResult,
    __version__,
    envelope,
    modes,
    run,
    run_case,
    swab,
    sweep,
    sweep_cases,
    trace_units,
    trip,
)

__all__ = [
    "Result",
    "Scenario",
    "ScenarioError",
    "SimulationError",
    "Simulator",
    "TripResult",
    "__version__",
    "envelope",
    "modes",
    "run",
    "run_case",
    "swab",
    "sweep",
    "sweep_cases",
    "trace_units",
    "trip",
]
