#!/usr/bin/python3
"""The seeded random benchmark on a Dask cluster: every gait on N seeded random command
sequences (and the paper scenarios), one simulation per task, pooled into the same table as
`pedgait bench-gaits` (docs/python.md).

  sweep.py --seeds 100                      # a local cluster, one worker per core
  sweep.py --scheduler tcp://HOST:8786      # an existing cluster (workers need pedgait)
  sweep.py --seeds 20 --speedup             # the local cluster against one worker
"""

import argparse
import os
import sys
import time

import pedgait


def run_job(bench, j):
    return bench.run_job(j)


def sweep(client, bench):
    """Every job of the bench on the cluster; the results in job order."""
    shared = client.scatter(bench, broadcast=True)
    futures = client.map(run_job, [shared] * bench.job_count, range(bench.job_count), pure=False)
    return client.gather(futures)


def local_client(workers):
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    return Client(cluster)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=100, help="random sequences (bench-gaits --count)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the first sequence")
    ap.add_argument("--duration", type=float, default=60, help="length of each sequence [s]")
    ap.add_argument("--gaits", default=None, help="comma-separated (default: bench-gaits')")
    ap.add_argument("--rules", default="both", choices=["both", "improved", "paper"])
    ap.add_argument("--robot", default=None, help="YAML robot file")
    ap.add_argument("--no-paper-scenarios", action="store_true",
                    help="the random set only (bench-gaits also runs paper-fig11 and fig12)")
    ap.add_argument("--sim", default="kinematic", choices=["kinematic", "ode"],
                    help="simulator (bench-gaits --sim): ode runs the physics simulation")
    ap.add_argument("--terrain", default="flat", choices=["flat", "rough"], help="physics terrain")
    ap.add_argument("--terrain-seeds", type=int, default=1,
                    help="rough terrain: every run on this many terrain seeds (1, 2, ...)")
    ap.add_argument("--scheduler", default=None, help="tcp://HOST:8786 of a running cluster")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="workers of the local cluster (default: the machine's cores)")
    ap.add_argument("--speedup", action="store_true",
                    help="also time the sweep on one local worker and report the speed-up")
    ap.add_argument("--out", default=None, help="write the table (Markdown) here")
    ap.add_argument("--csv", default=None, help="write the table (CSV) here")
    args = ap.parse_args()

    try:
        bench = pedgait.Bench(gaits=args.gaits.split(",") if args.gaits else None,
                              count=args.seeds, seed=args.seed, duration=args.duration,
                              rules=args.rules, robot=args.robot,
                              paper_scenarios=not args.no_paper_scenarios,
                              sim=args.sim, terrain=args.terrain,
                              terrain_seeds=args.terrain_seeds)
    except (pedgait.ConfigError, RuntimeError, ValueError) as e:
        print(f"sweep.py: {e}", file=sys.stderr)
        return 2
    if args.scheduler:
        from dask.distributed import Client

        client = Client(args.scheduler)
    else:
        client = local_client(args.workers)
    with client:
        workers = len(client.scheduler_info()["workers"])
        start = time.perf_counter()
        results = sweep(client, bench)
        elapsed = time.perf_counter() - start
    print(f"{bench.job_count} simulations on {workers} workers in {elapsed:.2f} s",
          file=sys.stderr)
    if args.speedup:
        with local_client(1) as one:
            start = time.perf_counter()
            alone = sweep(one, bench)
            single = time.perf_counter() - start
        assert bench.markdown(alone) == bench.markdown(results), "the table depends on the workers"
        print(f"one worker: {single:.2f} s; speed-up {single / elapsed:.2f}x on {workers} workers",
              file=sys.stderr)
    table = bench.markdown(results)
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write(table)
    if args.csv:
        with open(args.csv, "w") as f:
            f.write(bench.csv(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
