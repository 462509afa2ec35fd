"""A tripsim sweep on Dask: the cases of `tripsim sweep`, mapped over a Dask cluster with
the `tripsim` Python package, gathered into one Parquet dataset.

One machine (a LocalCluster of worker processes):

    python examples/dask_sweep.py --vary damping.loss_factor=0.005:0.010:6 \
        --vary "mud.density=1200 kg/m3,1260 kg/m3" --workers 2 --out out-dask

    python examples/dask_sweep.py --vary mud.density=1200:1320 --samples 200 --seed 1

A scenario with [trip] sweeps its trip, one row per trip (trip time, violations, the
worst margins with their stand and depth, peak hook load, swab and surge, ton-miles);
`--command run` sweeps its single-stand pull instead:

    python examples/dask_sweep.py examples/trip-out-4500m.toml --vary trip.speed=0.3:0.7:5

A SLURM cluster (dask-jobqueue; every node needs the tripsim package installed):

    from dask_jobqueue import SLURMCluster
    cluster = SLURMCluster(cores=32, processes=32, memory="64GB", walltime="01:00:00")
    cluster.scale(jobs=4)                 # 4 nodes, 128 workers
    client = Client(cluster)
    sweep(client, scenario, vary, out="out-dask")

Each task runs one case and returns only its row (inputs and summary), so memory stays
bounded by the table; a varied key the command does not read is refused by every task
(ValueError) before it runs anything. The rows are the rows of `tripsim sweep` for the
same cases: same columns, same numbers, case order.
"""

import argparse
import pathlib

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
from dask.distributed import Client, LocalCluster

import tripsim


def run_row(scenario, case, command=None):
    """One case's row of the sweep table (runs on a worker): the trip's row for a scenario
    with [trip], else the single-stand pull's; `command` ("run", "trip") chooses."""
    return tripsim.run_case(scenario, case, command=command)


def sweep(client, scenario, vary, samples=None, seed=0, out="out-dask", command=None):
    """Run the sweep's cases on the cluster of `client`; write OUT/part-0.parquet (one
    Parquet dataset, rows in case order) and return the table as a DataFrame."""
    cases = tripsim.sweep_cases(vary, samples=samples, seed=seed)
    # The scenario travels once to every worker, not once per task.
    [shared] = client.scatter([scenario], broadcast=True)
    futures = client.map(
        run_row, [shared] * len(cases), cases, [command] * len(cases), pure=False
    )
    rows = client.gather(futures)
    table = pd.DataFrame(rows).sort_values("case", kind="stable").reset_index(drop=True)
    table["case"] = table["case"].astype("float64")
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    pq.write_table(pa.Table.from_pandas(table, preserve_index=False), out / "part-0.parquet")
    return table


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", nargs="?", help="scenario file (default: the built-in paper case)")
    p.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE")
    p.add_argument("--vary", action="append", required=True, metavar="KEY.PATH=VALUES")
    p.add_argument("--samples", type=int)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--command", choices=["run", "trip"], help="default: trip for a scenario with [trip]")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default="out-dask")
    a = p.parse_args()
    scenario = tripsim.Scenario.from_toml(a.scenario) if a.scenario else tripsim.Scenario.default()
    for o in a.set:
        key, value = o.split("=", 1)
        scenario.set(key, value)
    with LocalCluster(n_workers=a.workers, threads_per_worker=1) as cluster, Client(cluster) as client:
        table = sweep(client, scenario, a.vary, a.samples, a.seed, a.out, a.command)
    print(f"{len(table)} cases -> {a.out}/part-0.parquet")


if __name__ == "__main__":
    main()
