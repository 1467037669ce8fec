"""clump, export and fidelity over many particles: --jobs, --jsonl, --resume, progress and summary lines, error
rows; one ctest test per case (tests/cli/CMakeLists.txt), named <command>_<check>.

usage: commands_sample_cli_test.py BINARY DATA_DIR WORK_DIR CASE — the helpers and exit codes of cli_test.py.
Every command runs in its own folder with relative output paths, so that two runs' files can be compared
byte for byte. The sample is examples/images/synthetic_sample.mhd (216 synthetic grains; 60 or 24 of them).
"""

import filecmp
import json
import os
import random
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test as t  # noqa: E402  (reads BINARY, DATA, WORK from sys.argv like this script)

check = t.check
WORK = t.WORK
SAMPLE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "images",
                                      "synthetic_sample.mhd"))
LABELS60 = ",".join(str(i) for i in range(1, 61))
LABELS24 = ",".join(str(i) for i in range(1, 25))

# Per command: the arguments of a run over many particles (outputs relative to the run's folder) and the
# verb of its summary line and its particle count. Cheap settings (1-3 s a run on two cores) that still do
# the real work; more than 20 particles, so that the runs print a summary line.
COMMANDS = {
    # 60 grains; EDT clumps of 3 spheres, each written to c.csv, c_2.csv, ... (--out numbering)
    "clump": (["clump", SAMPLE, "--labels", LABELS60, "--method", "edt", "--spheres", "3", "--div", "20", "--no-quality", "--out", "c.csv",
               "--json", "r.json"], "clumped", 60),
    # 60 grains into one VTK file; the JSON lists each particle as written in the batch
    "export": (["export", SAMPLE, "--labels", LABELS60, "--to", "vtk", "--density", "2650", "--units", "mm", "--out", "e.vtk", "--json",
                "r.json"], "exported", 60),
    # 24 grains: a faces level, the CSV, the charts and the distribution matching made from the rows
    "fidelity": (["fidelity", SAMPLE, "--labels", LABELS24, "--faces", "60", "--dims", "min_volume", "--no-hausdorff",
                  "--match-distribution", "60", "--json", "r.json", "--csv", "r.csv", "--charts", "charts"],
                 "swept", 24),
}


def command():
    return t.sys.argv[4].split("_", 1)[0]


def run_in(d, *args, expect=0):
    os.makedirs(d, exist_ok=True)
    p = subprocess.run([t.BINARY, *args], capture_output=True, text=True, timeout=300, cwd=d)
    check(p.returncode == expect, f"`grainshape {' '.join(args)}` in {d} exited with {p.returncode}, expected {expect}\n"
                                  f"--- stderr\n{p.stderr[-3000:]}")
    return p


def files_of(d):
    out = []
    for root, _, names in os.walk(d):
        for n in names:
            out.append(os.path.relpath(os.path.join(root, n), d))
    return sorted(out)


def same_dirs(a, b):
    fa, fb = files_of(a), files_of(b)
    check(fa == fb, f"different files in {a} and {b}: {sorted(set(fa) ^ set(fb))[:10]}")
    for name in fa:
        check(filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False), f"{name} differs between {a} and {b}")


def full_run(d, *extra, jobs="2", expect=0):
    args, _, _ = COMMANDS[command()]
    return run_in(d, *args, "--jobs", jobs, "--jsonl", "r.jsonl", *extra, expect=expect)


def check_rows(d):
    """The JSONL records: one per particle, in input order, with the key."""
    _, _, n = COMMANDS[command()]
    lines = open(os.path.join(d, "r.jsonl")).read().splitlines()
    check(len(lines) == n, f"{len(lines)} JSONL lines, expected {n}")
    names = []
    for line in lines:
        rec = json.loads(line)
        key = rec["key"]
        check(key["source"] == SAMPLE and len(key["hash"]) == 16 and key["parts"] == 1, f"bad key {key}")
        names.append(key["name"])
    check(names == [f"label {i}" for i in range(1, n + 1)], "records not in input order")
    return [json.loads(line) for line in lines]


def test_jobs_identical():
    cmd = command()
    args, verb, n = COMMANDS[cmd]
    p1 = full_run(os.path.join(WORK, "j1"), jobs="1")
    p2 = full_run(os.path.join(WORK, "j2"), jobs="2")
    same_dirs(os.path.join(WORK, "j1"), os.path.join(WORK, "j2"))
    untimed = [re.sub(r" in [0-9.e+-]+ s", " in T s", p.stderr) for p in (p1, p2)]
    check(untimed[0] == untimed[1], f"stderr differs beyond the elapsed time: {untimed}")
    summary = f"grainshape: {verb} {n} particles from 1 input in "
    check(summary in p1.stderr and f"{n} ok, 0 failed" in p1.stderr, f"no summary line: {p1.stderr[-2000:]}")
    records = check_rows(os.path.join(WORK, "j1"))
    doc = json.load(open(os.path.join(WORK, "j1", "r.json")))
    # the JSONL record is the particle's row of the final report
    if cmd == "clump":
        rows = doc["particles"]
        check(len(rows) == n and all(len(r["clump"]["xyzr"]) == r["clump"]["spheres"] for r in rows), "clump rows")
        for rec, row in zip(records, rows):
            rec.pop("key")
            check(rec == row, f"the JSONL record of {row['particle']} differs from its JSON row")
        # --out numbering: particle k > 1 goes to c_k.csv, the same spheres as its row
        spheres = [[float(v) for v in line.split(",")] for line in open(os.path.join(WORK, "j1", "c_5.csv"))
                   if line.strip() and not line.startswith("#") and not line.startswith("x")]
        check(len(spheres) == 3 and all(abs(a - b) <= 1e-12 * max(1, abs(b)) for s, r in zip(spheres, rows[4]["clump"]["xyzr"])
                                        for a, b in zip(s, r)), "c_5.csv holds the fifth particle's spheres")
    elif cmd == "export":
        parts = doc["particles"]
        check(len(parts) == n and [p["written_as"] for p in parts[:2]] == ["grain_1", "grain_2"], "export rows")
        for rec, part in zip(records, parts):
            w = rec["written"][0]
            check(w["volume"] == part["volume"] and w["principal_moments"] == part["principal_moments"],
                  "a particle written alone reports what the batch reports")
    else:
        check(len(doc["particles"]) == n and doc["distribution"]["particles"] == n, "fidelity rows")
        for rec, row in zip(records, doc["particles"]):
            rec.pop("key")
            check(rec == row, "the JSONL record differs from the particle's entry")
    v = run_in(os.path.join(WORK, "v"), *args, "--verbose")
    check(len([ln for ln in v.stderr.splitlines() if "label " in ln and "warning" not in ln]) >= n,
          f"--verbose: not a line per particle: {v.stderr[-1000:]}")
    q = run_in(os.path.join(WORK, "q"), *args, "--quiet")
    check(q.stderr == "", f"--quiet printed: {q.stderr[-1000:]}")
    # without --jsonl (export: the batch at once, no particle written alone) the same files
    os.remove(os.path.join(WORK, "j1", "r.jsonl"))
    same_dirs(os.path.join(WORK, "j1"), os.path.join(WORK, "q"))


def test_kill_and_resume():
    # each run is killed once it has logged a random number of particles (the kill lands anywhere in a
    # record's writing, or in the outputs of the particle being done), twice, then resumed to the end
    _, _, n = COMMANDS[command()]
    ref = os.path.join(WORK, "ref")
    full_run(ref)
    args, _, _ = COMMANDS[command()]
    for seed in (1, 2, 3):
        d = os.path.join(WORK, f"killed{seed}")
        os.makedirs(d)
        rng = random.Random(seed)
        log = os.path.join(d, "r.jsonl")
        kills = 0
        for attempt in range(3):
            p = subprocess.Popen([t.BINARY, *args, "--jobs", "2", "--jsonl", "r.jsonl"] + (["--resume"] if attempt else []),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=d)
            if attempt < 2:
                target = rng.randint(2, n - 5 if attempt == 0 else n - 2)
                while p.poll() is None:
                    if os.path.exists(log) and open(log, "rb").read().count(b"\n") >= target:
                        time.sleep(rng.uniform(0, 0.02))
                        p.send_signal(signal.SIGKILL)
                        kills += 1
                        break
                    time.sleep(0.002)
            p.wait(timeout=300)
        check(p.returncode == 0, f"the resumed run exited with {p.returncode}")
        check(kills >= 1, f"killed {kills} times")
        same_dirs(ref, d)


def test_torn_line():
    d = os.path.join(WORK, "torn")
    full_run(d)
    ref_log = open(os.path.join(d, "r.jsonl"), "rb").read()
    ref = os.path.join(WORK, "torn_ref")
    os.makedirs(ref)
    for name in files_of(d):
        os.makedirs(os.path.dirname(os.path.join(ref, name)), exist_ok=True)
        with open(os.path.join(d, name), "rb") as a, open(os.path.join(ref, name), "wb") as b:
            b.write(a.read())
    lines = ref_log.split(b"\n")
    # after 20 good records, the next one half written (no newline), or a line that is not JSON
    for tail in (lines[20][: len(lines[20]) // 2], b"{not json\n"):
        with open(os.path.join(d, "r.jsonl"), "wb") as f:
            f.write(b"\n".join(lines[:20]) + b"\n" + tail)
        p = full_run(d, "--resume")
        check("20 resumed" in p.stderr, f"expected 20 resumed records: {p.stderr[-1000:]}")
        same_dirs(ref, d)
    p = run_in(d, *COMMANDS[command()][0], "--resume", expect=1)
    check("--jsonl" in p.stderr, f"--resume without --jsonl: no hint at --jsonl: {p.stderr}")


def test_bad_input():
    cmd = command()
    d = os.path.join(WORK, "bad")
    os.makedirs(d)
    bad = os.path.join(d, "garbage.stl")
    with open(bad, "w") as f:
        f.write("solid x\n facet normal 0 0 1\n oops\n")
    files = [t.CUBE, bad, t.OPEN_CUBE] * 8  # 24 inputs: many, so a summary line, no per-particle lines
    args = {"clump": ["clump", *files, "--method", "favier", "--spheres", "2", "--no-quality", "--json", "r.json"],
            "export": ["export", *files, "--to", "yade-polyhedra", "--density", "1", "--units", "m", "--out", "e.txt",
                       "--json", "r.json"],
            "fidelity": ["fidelity", *files, "--faces", "8", "--no-hausdorff", "--json", "r.json"]}[cmd]
    p = run_in(d, *args, "--jsonl", "r.jsonl", expect=2)
    doc = json.load(open(os.path.join(d, "r.json")))
    errors = [ln for ln in p.stderr.splitlines() if "garbage.stl" in ln]
    check(len(errors) == 8, f"one error line per unreadable input: {len(errors)}")
    check("8 ok, 8 failed; 8 inputs could not be read" in p.stderr, f"no failure count: {p.stderr[-1500:]}")
    if cmd == "clump":
        check(len(doc["particles"]) == 16 and len(doc["errors"]) == 16, "8 clumps, 8 error rows, 8 unreadable")
        check(sum("error" in r for r in doc["particles"]) == 8, "8 error rows")
    elif cmd == "export":
        check(len(doc["particles"]) == 8 and len(doc["errors"]) == 16, "8 written, 16 errors")
        rows = [ln for ln in open(os.path.join(d, "e.txt")) if ln.strip() and not ln.startswith("#")]
        check(len(rows) > 0, "the good cubes are written")
    else:
        check(len(doc["particles"]) == 24 and sum("error" in r for r in doc["particles"]) == 16, "fidelity rows")
    # without --jsonl the same report (export: the batch fails, then each particle is written alone)
    run_in(os.path.join(d, "nolog"), *[a if a != "r.json" else "r2.json" for a in args], expect=2)
    check(json.load(open(os.path.join(d, "nolog", "r2.json"))) == doc, "the report differs without --jsonl")
    first = open(os.path.join(d, "r.jsonl")).read()
    check(len(first.splitlines()) == 24, "one record per input or particle")
    before = {name: open(os.path.join(d, name), "rb").read() for name in files_of(d)}
    p = run_in(d, *args, "--jsonl", "r.jsonl", "--resume", expect=2)
    check(open(os.path.join(d, "r.jsonl")).read() == first, "resuming a finished run changed its log")
    check("24 resumed" in p.stderr, f"{p.stderr[-500:]}")
    for name, text in before.items():
        check(open(os.path.join(d, name), "rb").read() == text, f"resuming a finished run changed {name}")


for _name in ("jobs_identical", "kill_and_resume", "torn_line", "bad_input"):
    for _cmd in COMMANDS:
        globals()[f"test_{_cmd}_{_name}"] = globals()[f"test_{_name}"]

if __name__ == "__main__":
    sys.exit(t.main(globals()))
