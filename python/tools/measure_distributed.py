"""Measures grainshape.distributed on this machine (docs/distributed.md, "Measured"): the scheduler's cost
per task (no-op tasks through the same task function), and particles per second of the same inputs run by
the serial CLI (--jobs 1), in this process (client=None) and on LocalClusters of 1 and 2 worker processes,
in one run so that the ratios compare like with like. Writes a CSV (stdout or the path given).

    PYTHONPATH=build/python /usr/bin/python3 python/tools/measure_distributed.py build/bin/grainshape out.csv
"""

import csv
import os
import resource
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import grainshape.distributed as gd
from distributed import Client, LocalCluster, wait

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cluster(n):
    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)


def overhead(rows, n_tasks=2000, n_serial=100):
    spec = {"op_name": "characterise", "load": {}, "analysis": {}, "repair": False, "op": {}, "run_id": None}
    with cluster(2) as c, Client(c) as client:
        client.submit(gd._run_unit, spec, [], set(), pure=False).result()  # warm: imports on the workers
        t = time.perf_counter()
        fs = [client.submit(gd._run_unit, spec, [], set(), pure=False) for _ in range(n_tasks)]
        wait(fs)
        dt = time.perf_counter() - t
        rows.append(("scheduler", "no-op tasks, 2 workers: wall per task (throughput)", n_tasks, dt, dt / n_tasks * 1e3, "ms"))
        del fs
        lat = []
        for _ in range(n_serial):
            t = time.perf_counter()
            client.submit(gd._run_unit, spec, [], set(), pure=False).result()
            lat.append(time.perf_counter() - t)
        rows.append(("scheduler", "one no-op task, submit to result (median latency)", n_serial, sum(lat),
                     statistics.median(lat) * 1e3, "ms"))


def throughput(rows, name, inputs, cli_flags, options, cli_path):
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="gs-measure-"))
    paths = gd.expand_inputs(inputs)
    t = time.perf_counter()
    c = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([cli_path, "characterise", *paths, *cli_flags, "--jobs", "1", "--quiet", "--jsonl", tmp / "cli.jsonl"],
                   capture_output=True, text=True)
    dt = time.perf_counter() - t
    c2 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = c2.ru_utime + c2.ru_stime - c.ru_utime - c.ru_stime
    n = sum(1 for _ in open(tmp / "cli.jsonl"))
    rows.append((name, "serial CLI (--jobs 1): wall", n, dt, n / dt, "particles/s"))
    rows.append((name, "serial CLI (--jobs 1): CPU per particle", n, cpu, cpu / n, "s"))
    reference = sorted(open(tmp / "cli.jsonl").read().splitlines())
    t = time.perf_counter()
    run = gd.characterise(inputs, None, jsonl=str(tmp / "here.jsonl"), progress=False, **options)
    dt = time.perf_counter() - t
    rows.append((name, "distributed, client=None (this process)", run.particles, dt, run.particles / dt, "particles/s"))
    assert sorted(open(tmp / "here.jsonl").read().splitlines()) == reference
    for workers in (1, 2):
        with cluster(workers) as c, Client(c) as client:
            t = time.perf_counter()
            run = gd.characterise(inputs, client, jsonl=str(tmp / f"dask{workers}.jsonl"), progress=False, **options)
            dt = time.perf_counter() - t
        assert sorted(open(tmp / f"dask{workers}.jsonl").read().splitlines()) == reference
        rows.append((name, f"LocalCluster, {workers} worker process(es), {run.tasks} tasks: wall", run.particles, dt,
                     run.particles / dt, "particles/s"))
        rows.append((name, f"LocalCluster, {workers} worker process(es): task CPU per particle", run.particles,
                     run.task_cpu, run.task_cpu / run.particles, "s"))
        rows.append((name, f"LocalCluster, {workers} worker process(es): task wall per particle", run.particles,
                     run.task_seconds, run.task_seconds / run.particles, "s"))


def main():
    cli_path = sys.argv[1]
    out = open(sys.argv[2], "w", newline="") if len(sys.argv) > 2 else sys.stdout
    rows = [("what", "how", "n", "seconds", "value", "unit")]
    rows.append(("machine", f"cores {os.cpu_count()}, load average at start {os.getloadavg()[0]:.2f}", "", "", "", ""))
    overhead(rows)
    # The bundled grains, four times (four folders of links: different sources, so different keys).
    links = pathlib.Path(tempfile.mkdtemp(prefix="gs-grains-"))
    grains = sorted((ROOT / "examples" / "grains").glob("*.ply")) + sorted((ROOT / "examples" / "grains").glob("*.stl"))
    folders = []
    for k in range(4):
        d = links / f"copy{k}"
        d.mkdir()
        for g in grains:
            (d / g.name).symlink_to(g)
        folders.append(str(d))
    throughput(rows, "bundled grains x4, defaults", folders, [], {}, cli_path)
    labels = list(range(1, 17))
    throughput(rows, "synthetic_sample.mhd labels 1-16, defaults", [str(ROOT / "examples/images/synthetic_sample.mhd")],
               ["--labels", ",".join(map(str, labels))], {"labels": labels}, cli_path)
    rows.append(("machine", f"load average at end {os.getloadavg()[0]:.2f}", "", "", "", ""))
    w = csv.writer(out)
    for r in rows:
        w.writerow([f"{x:.4g}" if isinstance(x, float) else x for x in r])


if __name__ == "__main__":
    main()
