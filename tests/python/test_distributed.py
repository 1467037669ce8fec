"""grainshape.distributed on a LocalCluster of 2 worker processes on 127.0.0.1 (docs/distributed.md):
the records equal `grainshape characterise --jsonl` (a serial CLI run, the independent reference) byte
for byte; a worker SIGKILLed mid-run loses nothing; a particle that aborts its worker is retried, then
reported as one error record; a run whose client was killed resumes without redoing finished particles.
Every test stops its cluster and runs under its own time bound (SIGALRM)."""

import contextlib
import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import grainshape.distributed as gd
from conftest import EXAMPLES, GRAINS, cli, run_cli

dask = pytest.importorskip("dask")
distributed = pytest.importorskip("distributed")

IMAGE = EXAMPLES / "images" / "synthetic_sample.mhd"
LABELS = list(range(1, 7))
# Roundness off keeps the run short; the records still hold every other key of the CLI's.
OPTIONS = dict(labels=LABELS, roundness=False)
CLI_FLAGS = ["--labels", ",".join(map(str, LABELS)), "--no-roundness"]
INPUTS = [str(EXAMPLES / "grains"), str(IMAGE)]
TOTAL = len(GRAINS) + len(LABELS)


@contextlib.contextmanager
def time_bound(seconds):
    """Fails the test (instead of hanging the suite) when its body runs longer than `seconds`."""

    def expire(signum, frame):
        raise TimeoutError(f"test exceeded its time bound of {seconds} s")

    old = signal.signal(signal.SIGALRM, expire)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


@contextlib.contextmanager
def local_cluster(allowed_failures=None, env=None):
    """2 worker processes (1 thread each) on 127.0.0.1 and a client; closed on exit, whatever happened."""
    saved = {k: os.environ.get(k) for k in (env or {})}
    os.environ.update(env or {})
    config = {"distributed.scheduler.allowed-failures": allowed_failures} if allowed_failures is not None else {}
    try:
        with dask.config.set(config):
            cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                               dashboard_address=None)
            try:
                with distributed.Client(cluster) as client:
                    yield client
            finally:
                cluster.close()
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@pytest.fixture(autouse=True)
def worker_tmp(tmp_path, monkeypatch):
    """The workers' temporary files (Dask's worker space, the crash markers) in the test's own folder."""
    d = tmp_path / "workers"
    d.mkdir()
    monkeypatch.setenv("TMPDIR", str(d))
    return d


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The serial CLI run (--jobs 1) of the same inputs and options: its JSONL text, in input order."""
    cli()
    out = tmp_path_factory.mktemp("serial") / "serial.jsonl"
    r = run_cli("characterise", *gd.expand_inputs(INPUTS), *CLI_FLAGS, "--jobs", "1", "--jsonl", out, "--json",
                out.with_suffix(".json"), "--quiet")
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert len(text.splitlines()) == TOTAL
    return text


def sorted_lines(text):
    return sorted(text.splitlines())


def lines_of(path):
    with open(path, "rb") as f:
        return f.read().count(b"\n")


def test_inputs_expand_like_the_cli():
    paths = gd.expand_inputs(INPUTS)
    assert paths == [str(g) for g in sorted(GRAINS, key=lambda p: p.name)] + [str(IMAGE)]


def test_cluster_equals_serial_cli(tmp_path, serial):
    jsonl = tmp_path / "dask.jsonl"
    with time_bound(120), local_cluster() as client:
        run = gd.characterise(INPUTS, client, jsonl=str(jsonl), progress=False, **OPTIONS)
    # Byte for byte after sorting; in input order the run's records are the serial run's lines exactly.
    assert sorted_lines(jsonl.read_text()) == sorted_lines(serial)
    assert run.lines() == serial
    assert (run.particles, run.ok, run.failed, run.resumed) == (TOTAL, TOTAL, 0, 0)
    assert run.tasks > 2  # the image was split into label ranges, the grains batched
    # The CLI resumes the distributed log (every particle is done: nothing is analysed) into the same
    # report as its own run, and `grainshape report` reads the log.
    out = tmp_path / "resumed.json"
    log = jsonl.read_bytes()
    r = run_cli("characterise", *gd.expand_inputs(INPUTS), *CLI_FLAGS, "--jsonl", jsonl, "--resume", "--json", out)
    assert r.returncode == 0, r.stderr
    assert jsonl.read_bytes() == log  # nothing cut, nothing appended: every particle was found done
    doc = json.loads(out.read_text())
    assert [p["name"] for p in doc["particles"]] == [json.loads(x)["name"] for x in serial.splitlines()]
    assert doc["particles"] == [{k: v for k, v in json.loads(x).items() if k != "key"} for x in serial.splitlines()]
    r = run_cli("report", jsonl, "--out", tmp_path / "report", "--no-meshes")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "report" / "summary.json").stat().st_size > 0


def test_info_with_repair_equals_serial_cli(tmp_path):
    # grainshape info --repair: each particle repaired first, its components as records part k of n.
    files = gd.expand_inputs(INPUTS[:1])
    r = run_cli("info", *files, "--repair", "--jobs", "1", "--quiet", "--jsonl", tmp_path / "cli.jsonl")
    assert r.returncode == 0, r.stderr
    with time_bound(60), local_cluster() as client:
        run = gd.info(files, client, jsonl=str(tmp_path / "dask.jsonl"), repair=True, progress=False)
    assert sorted_lines((tmp_path / "dask.jsonl").read_text()) == sorted_lines((tmp_path / "cli.jsonl").read_text())
    assert run.particles == len(GRAINS)


def test_command_line_usage_errors():
    script = os.path.join(os.path.dirname(cli()), "grainshape-dask")
    r = subprocess.run([sys.executable, script, "characterise", str(GRAINS[0]), "--local", "1", "--resume"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "--resume needs --jsonl" in r.stderr
    r = subprocess.run([sys.executable, script, "characterise", str(GRAINS[0])], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode != 0 and "--scheduler" in r.stderr  # where to run is required


def test_worker_killed_mid_run(tmp_path, serial):
    jsonl = tmp_path / "dask.jsonl"
    killed = {}

    with time_bound(150), local_cluster() as client:
        pids = client.run(os.getpid)

        def kill_one():
            # Once some particles are in, SIGKILL a worker that is running a task (not one that is idle).
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                if jsonl.exists() and lines_of(jsonl) >= 3:
                    busy = [w for w, keys in client.processing().items() if keys and w in pids]
                    if busy:
                        killed["lines"] = lines_of(jsonl)
                        killed["worker"] = busy[0]
                        os.kill(pids[busy[0]], signal.SIGKILL)
                        return
                time.sleep(0.05)

        t = threading.Thread(target=kill_one)
        t.start()
        run = gd.characterise(INPUTS, client, jsonl=str(jsonl), progress=False, batch=1, **OPTIONS)
        t.join()
    assert killed, "no worker was killed"
    assert killed["lines"] < TOTAL  # mid-run
    assert sorted_lines(jsonl.read_text()) == sorted_lines(serial)
    assert (run.particles, run.ok, run.crashed) == (TOTAL, TOTAL, 0)


def test_poisoned_input_retried_then_reported(tmp_path, serial):
    poisoned = next(str(g) for g in GRAINS if g.name == "Tetrahedron.stl")
    jsonl = tmp_path / "dask.jsonl"
    # Each task runs at most twice before Dask gives up on it (allowed-failures 1); the test-only hook makes
    # a worker abort (SIGABRT, as a crashing native reader would) before it analyses the poisoned particle.
    with time_bound(150), local_cluster(allowed_failures=1, env={gd._TEST_ABORT_ENV: "Tetrahedron"}) as client:
        run = gd.characterise([str(EXAMPLES / "grains")], client, jsonl=str(jsonl), progress=False, batch=3,
                              roundness=False)
    records = [json.loads(x) for x in jsonl.read_text().splitlines()]
    assert len(records) == len(GRAINS)
    bad = [r for r in records if r["source"] == poisoned]
    assert len(bad) == 1 and "died every time" in bad[0]["error"] and bad[0]["error"].startswith(poisoned)
    assert run.crashed == 1 and run.failed == 1 and run.ok == len(GRAINS) - 1
    # Its key is the particle's (the CLI's hash), so the CLI resumes it as done, as one failed particle.
    expected = {json.loads(x)["key"]["source"]: json.loads(x) for x in serial.splitlines()}
    assert bad[0]["key"] == expected[poisoned]["key"]
    # Every other particle is the serial run's, byte for byte.
    good = sorted(x for x in jsonl.read_text().splitlines() if json.loads(x)["source"] != poisoned)
    assert good == sorted(x for x in serial.splitlines() if json.loads(x)["source"] in
                          {str(g) for g in GRAINS} - {poisoned})
    log = jsonl.read_bytes()
    r = run_cli("characterise", *gd.expand_inputs([EXAMPLES / "grains"]), "--no-roundness", "--jsonl", jsonl,
                "--resume", "--json", tmp_path / "resumed.json")
    assert r.returncode == 2, r.stderr
    assert jsonl.read_bytes() == log  # all 7 found done, the crashed one as its error record
    assert len(json.loads((tmp_path / "resumed.json").read_text())["errors"]) == 1


def test_resume_after_client_killed(tmp_path, serial):
    jsonl = tmp_path / "dask.jsonl"
    script = os.path.join(os.path.dirname(cli()), "grainshape-dask")
    with time_bound(170):
        # The client (and its LocalCluster's processes: one process group) is SIGKILLed once some
        # particles are written.
        p = subprocess.Popen([sys.executable, script, "characterise", *INPUTS, *CLI_FLAGS, "--local", "2", "--batch",
                              "1", "--jsonl", jsonl, "--quiet"], start_new_session=True, stderr=subprocess.PIPE)
        try:
            deadline = time.monotonic() + 90
            while time.monotonic() < deadline and p.poll() is None:
                if jsonl.exists() and lines_of(jsonl) >= 4:
                    break
                time.sleep(0.05)
        finally:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, signal.SIGKILL)
            p.wait()
        assert p.returncode == -signal.SIGKILL, p.stderr.read().decode()
        before = lines_of(jsonl)
        assert 4 <= before < TOTAL
        # A torn last line, as a kill in the middle of a write leaves: cut, and that particle redone.
        with open(jsonl, "ab") as f:
            f.write(b'{"key":{"source":"torn')
        with local_cluster() as client:
            run = gd.characterise(INPUTS, client, jsonl=str(jsonl), resume=True, progress=False, **OPTIONS)
    assert run.resumed == before and run.particles == TOTAL
    assert run.ok == TOTAL - before  # only the particles not in the log were analysed
    text = jsonl.read_text()
    assert sorted_lines(text) == sorted_lines(serial)  # none lost, none twice, no torn line
    assert run.lines() == serial


def test_clump_fidelity_export_cluster_equals_local(tmp_path):
    files = [str(g) for g in GRAINS[:3]]
    with time_bound(120), local_cluster() as client:
        for name, call in (("clump", lambda c, j, o: gd.clump(files, c, jsonl=j, out=o, method="favier", spheres=4,
                                                            progress=False)),
                           ("fidelity", lambda c, j, o: gd.fidelity(files, c, jsonl=j, out=o, faces=[60, 30],
                                                                    progress=False)),
                           ("export", lambda c, j, o: gd.export(files, c, jsonl=j, out=o, target="vtk", input_unit="mm",
                                                                density=2650, progress=False))):
            here = call(None, str(tmp_path / f"{name}_here.jsonl"), str(tmp_path / f"{name}_here"))
            there = call(client, str(tmp_path / f"{name}_dask.jsonl"), str(tmp_path / f"{name}_dask"))
            a = (tmp_path / f"{name}_here.jsonl").read_text().replace(f"{name}_here", "OUT")
            b = (tmp_path / f"{name}_dask.jsonl").read_text().replace(f"{name}_dask", "OUT")
            assert sorted_lines(a) == sorted_lines(b)
            assert here.ok == there.ok == 3
    records = [json.loads(x) for x in (tmp_path / "clump_dask.jsonl").read_text().splitlines()]
    for r in records:
        assert r["clump"]["spheres"] == 4
        # The union of the spheres is no larger than their sum (exact union, clump/union_properties.h).
        assert 0 < r["clump"]["volume"] <= r["clump"]["sphere_volume_sum"] * (1 + 1e-12)
        assert os.path.exists(r["clump"]["file"])
    for x in (tmp_path / "fidelity_dask.jsonl").read_text().splitlines():
        levels = json.loads(x)["levels"]
        assert [lv["faces"] <= lv["target_faces"] for lv in levels] == [True, True]
    # Exported in kg/m: the mass is the density times the volume (mm^3 to m^3).
    for x in (tmp_path / "export_dask.jsonl").read_text().splitlines():
        e = json.loads(x)["export"]
        assert e["mass"] == pytest.approx(2650 * e["volume"], rel=1e-12)
        assert all(os.path.getsize(f) > 0 for f in e["files"])
