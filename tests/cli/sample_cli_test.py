"""Runs over many particles: --jobs, --jsonl, --resume, progress and summary lines; one ctest test per case.

usage: sample_cli_test.py BINARY DATA_DIR WORK_DIR CASE — the helpers and exit codes of cli_test.py. The
sample is examples/images/synthetic_sample.mhd (216 synthetic grains, made by make_synthetic_sample.py).
"""

import filecmp
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test as t  # noqa: E402  (reads BINARY, DATA, WORK from sys.argv like this script)

check, run = t.check, t.run
WORK = t.WORK
SAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "images", "synthetic_sample.mhd")
# 40 grains, the costly inscribed sphere and roundness off: about 0.1 s per grain on one core.
LABELS = ",".join(str(i) for i in range(1, 41))
FAST = ["characterise", SAMPLE, "--labels", LABELS, "--no-roundness", "--no-inscribed-sphere"]


def outputs(d, *extra, jobs="2", expect=0, jsonl=True):
    os.makedirs(d, exist_ok=True)
    args = [*FAST, "--jobs", jobs, "--json", os.path.join(d, "r.json"), "--csv", os.path.join(d, "r.csv"), *extra]
    if jsonl:
        args += ["--jsonl", os.path.join(d, "r.jsonl")]
    return run(*args, expect=expect)


def same_files(a, b, names=("r.json", "r.csv", "r.jsonl")):
    for name in names:
        check(filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False),
              f"{name} differs between {a} and {b}")


def test_jobs_identical():
    p1 = outputs(os.path.join(WORK, "j1"), jobs="1")
    p2 = outputs(os.path.join(WORK, "j2"), jobs="2")
    same_files(os.path.join(WORK, "j1"), os.path.join(WORK, "j2"))
    untimed = [re.sub(r" in [0-9.e+-]+ s", " in T s", p.stderr) for p in (p1, p2)]
    check(untimed[0] == untimed[1], f"stderr differs beyond the elapsed time: {untimed}")
    doc = json.load(open(os.path.join(WORK, "j1", "r.json")))
    check(len(doc["particles"]) == 40, f"{len(doc['particles'])} particles, expected 40")
    check([p["name"] for p in doc["particles"]] == [f"label {i}" for i in range(1, 41)], "not in input order")
    lines = open(os.path.join(WORK, "j1", "r.jsonl")).read().splitlines()
    check(len(lines) == 40, f"{len(lines)} JSONL lines")
    for line, p in zip(lines, doc["particles"]):
        rec = json.loads(line)
        key = rec.pop("key")
        check(key["source"] == p["source"] and key["name"] == p["name"] and len(key["hash"]) == 16, f"bad key {key}")
        check(rec == p, f"the JSONL record of {p['name']} differs from its JSON entry")
    # 40 particles: no per-particle lines, one summary line with the counts
    check(p1.stderr.count("\n") == 1 and "characterised 40 particles from 1 input" in p1.stderr and "40 ok, 0 failed"
          in p1.stderr, f"unexpected stderr: {p1.stderr}")
    v = run(*FAST, "--verbose", expect=0)
    check(v.stderr.count("[label") == 40, "--verbose: not a line per particle")
    q = run(*FAST, "--quiet", "--json", os.path.join(WORK, "q.json"), expect=0)
    check(q.stderr == "", f"--quiet printed: {q.stderr}")


def test_kill_and_resume():
    # all 216 grains; each run is killed once it has logged a random number of particles (so the kill
    # lands mid-run, at any moment of a record's writing), twice, and then resumed to the end
    every = ["characterise", SAMPLE, "--no-roundness", "--no-inscribed-sphere", "--jobs", "2"]

    def args(d):
        return [*every, "--json", os.path.join(d, "r.json"), "--csv", os.path.join(d, "r.csv"),
                "--jsonl", os.path.join(d, "r.jsonl")]

    ref = os.path.join(WORK, "ref")
    os.makedirs(ref)
    run(*args(ref), expect=0)
    for seed in (1, 2, 3):
        d = os.path.join(WORK, f"killed{seed}")
        os.makedirs(d)
        rng = random.Random(seed)
        log = os.path.join(d, "r.jsonl")
        kills = 0
        for attempt in range(3):
            p = subprocess.Popen([t.BINARY, *args(d)] + (["--resume"] if attempt else []), stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
            if attempt < 2:
                target = rng.randint(5, 200)
                while p.poll() is None:
                    if os.path.exists(log) and open(log, "rb").read().count(b"\n") >= target:
                        time.sleep(rng.uniform(0, 0.05))
                        p.send_signal(signal.SIGKILL)
                        kills += 1
                        break
                    time.sleep(0.005)
            p.wait(timeout=300)
        check(p.returncode == 0, f"the resumed run exited with {p.returncode}")
        check(kills == 2, f"killed {kills} times, expected 2")
        same_files(ref, d)


def test_torn_and_foreign_lines():
    d = os.path.join(WORK, "torn")
    outputs(d, jobs="2")
    ref = open(os.path.join(d, "r.jsonl"), "rb").read()
    lines = ref.split(b"\n")
    # the last record half written (no newline), then a line that is not JSON after 30 good ones
    for tail in (lines[29][: len(lines[29]) // 2], b"{not json\n"):
        with open(os.path.join(d, "r.jsonl"), "wb") as f:
            f.write(b"\n".join(lines[:29]) + b"\n" + tail)
        p = outputs(d, "--resume", jobs="2")
        check(open(os.path.join(d, "r.jsonl"), "rb").read() == ref, "the torn line was not redone exactly")
        check("29 resumed" in p.stderr, f"expected 29 resumed records: {p.stderr}")


def test_resume_usage():
    p = run(*FAST, "--resume", expect=1)
    check("--jsonl" in p.stderr, f"no hint at --jsonl: {p.stderr}")
    p = run(*FAST, "--jsonl", os.path.join(WORK, "no", "such", "dir", "r.jsonl"), expect=2)
    check("r.jsonl" in p.stderr, f"the message does not name the file: {p.stderr}")


def test_bad_input_in_sample():
    d = os.path.join(WORK, "bad")
    os.makedirs(d)
    bad = os.path.join(d, "garbage.stl")
    with open(bad, "w") as f:
        f.write("solid x\n facet normal 0 0 1\n oops\n")
    files = [t.CUBE, bad, t.OPEN_CUBE] * 8  # 24 inputs: many, so no per-particle lines
    p = run("info", *files, "--jsonl", os.path.join(d, "r.jsonl"), "--json", os.path.join(d, "r.json"), expect=2)
    doc = json.load(open(os.path.join(d, "r.json")))
    check(len(doc["errors"]) == 8 and len(doc["particles"]) == 16, "one bad file cost other particles")
    check("16 ok, 0 failed; 8 inputs could not be read" in p.stderr, f"no failure count: {p.stderr}")
    first = open(os.path.join(d, "r.jsonl")).read()
    p = run("info", *files, "--jsonl", os.path.join(d, "r.jsonl"), "--json", os.path.join(d, "r2.json"), "--resume",
            expect=2)
    check(open(os.path.join(d, "r.jsonl")).read() == first, "resuming a finished run changed its log")
    check(json.load(open(os.path.join(d, "r2.json"))) == doc, "resumed report differs")


def test_special_file_targets():
    # --json to a FIFO (like /dev/null or /dev/stdout): written in place, never replaced by a regular file
    d = os.path.join(WORK, "special")
    os.makedirs(d, exist_ok=True)
    fifo = os.path.join(d, "out.fifo")
    if os.path.exists(fifo):
        os.remove(fifo)
    os.mkfifo(fifo)
    import threading
    got = []
    reader = threading.Thread(target=lambda: got.append(open(fifo).read()))
    reader.start()
    run("characterise", SAMPLE, "--labels", "1,2", "--no-roundness", "--no-inscribed-sphere", "--json", fifo, expect=0)
    reader.join(60)
    check(not reader.is_alive(), "nothing was written to the FIFO")
    import stat
    check(stat.S_ISFIFO(os.stat(fifo).st_mode), "the FIFO was replaced by a regular file")
    check(len(json.loads(got[0])["particles"]) == 2, "the FIFO did not receive the JSON document")


def test_report():
    # two series (a JSON report and a JSONL log of other grains); the statistics recomputed here
    d = os.path.join(WORK, "rep")
    outputs(d, jobs="2")
    run("characterise", SAMPLE, "--labels", "41,42,43,44,45,46", "--no-roundness", "--no-inscribed-sphere", "--jsonl",
        os.path.join(d, "b.jsonl"), "--json", os.path.join(d, "b.json"), expect=0)
    out = os.path.join(d, "report")
    p = run("report", os.path.join(d, "r.json"), os.path.join(d, "b.jsonl"), "--out", out, expect=0)
    check("46 particles in 2 series" in p.stderr, f"unexpected stderr: {p.stderr}")
    summary = json.load(open(os.path.join(out, "summary.json")))
    check([s["name"] for s in summary["series"]] == ["r", "b"], "series names")
    doc = json.load(open(os.path.join(d, "r.json")))
    conv = sorted(q["convexity"] for q in doc["particles"])
    st = summary["series"][0]["indices"]["convexity"]
    n = len(conv)
    mean = sum(conv) / n
    sd = (sum((x - mean) ** 2 for x in conv) / (n - 1)) ** 0.5

    def quantile(v, q):  # Hyndman & Fan definition 7
        h = (len(v) - 1) * q
        lo = int(h)
        return v[lo] + (h - lo) * (v[min(lo + 1, len(v) - 1)] - v[lo])

    check(st["count"] == 40 and abs(st["mean"] - mean) < 1e-12 and abs(st["sd"] - sd) < 1e-12, f"convexity summary {st}")
    for key, q in (("p05", 0.05), ("p25", 0.25), ("p50", 0.5), ("p90", 0.9)):
        check(abs(st[key] - quantile(conv, q)) < 1e-12, f"convexity {key}")
    counts = {}
    for q in doc["particles"]:
        c = q["form"]["min_volume"]["zingg"]["class"]
        counts[c] = counts.get(c, 0) + 1
    got = {k: v["count"] for k, v in summary["series"][0]["classes"]["form.min_volume.zingg"].items()}
    check(got == counts, f"Zingg counts {got} != {counts}")
    # grading: mass-weighted percent passing at the sieve size sqrt((S^2 + I^2)/2)
    sizes = sorted(((((q["form"]["min_volume"]["dimensions"][0] ** 2 + q["form"]["min_volume"]["dimensions"][1] ** 2) / 2)
                     ** 0.5, q["mass"]) for q in doc["particles"]))
    total = sum(m for _, m in sizes)
    g = summary["series"][0]["grading"]
    check(abs(g["passing"][0] - 100 * sizes[0][1] / total) < 1e-9 and g["passing"][-1] == 100, "grading passing")
    check(g["size"][0] == sizes[0][0], "grading sizes")
    check(g["D10"] <= g["D30"] <= g["D50"] <= g["D60"] and abs(g["Cu"] - g["D60"] / g["D10"]) < 1e-12, "D values")
    for name in ("zingg.svg", "angelidakis_ternary.svg", "sneed_folk_ternary.svg", "grading.svg", "sphericity.svg"):
        text = open(os.path.join(out, name)).read()
        check(text.startswith("<svg") and text.count("<circle") + text.count("<polyline") >= 2, f"{name} is empty")
    # box plots per class: one box per class that has particles, its n the class count over both series
    both = dict(counts)
    for q in json.load(open(os.path.join(d, "b.json")))["particles"]:
        c = q["form"]["min_volume"]["zingg"]["class"]
        both[c] = both.get(c, 0) + 1
    box = open(os.path.join(out, "sphericity_by_zingg.svg")).read()
    for c, n in both.items():
        check(f">{c}</text>" in box and f"n = {n}<" in box, f"the Zingg box plot lacks class {c} (n = {n})")
    check(box.count("<rect") >= 2 + len(both), "one box per class")  # the background, the frame and the boxes
    for name in ("convexity_by_zingg.svg", "roundness_by_zingg.svg", "sphericity_by_angelidakis.svg",
                 "convexity_by_angelidakis.svg", "roundness_by_angelidakis.svg"):
        check(open(os.path.join(out, name)).read().startswith("<svg"), f"no {name}")
    # a PNG copy of every SVG chart (rsvg-convert, Debian librsvg2-bin, when installed)
    svgs = sorted(n for n in os.listdir(out) if n.endswith(".svg"))
    have_rsvg = shutil.which("rsvg-convert") is not None
    for name in svgs:
        png = os.path.join(out, name[:-4] + ".png")
        if have_rsvg:
            check(open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{png} is not a PNG")
    # the same input twice gives the same bytes, PNGs included (the same rsvg-convert and fonts)
    run("report", os.path.join(d, "r.json"), os.path.join(d, "b.jsonl"), "--out", out + "2", expect=0)
    for name in os.listdir(out):
        check(filecmp.cmp(os.path.join(out, name), os.path.join(out + "2", name), shallow=False), f"{name} differs")
    run("report", os.path.join(d, "r.csv"), "--out", out + "3", expect=2)
    # without rsvg-convert: the SVGs and the page, and a line saying the PNGs were skipped
    env = dict(os.environ, PATH=os.path.join(d, "no_such_bin"))
    q = subprocess.run([t.BINARY, "report", os.path.join(d, "r.json"), "--out", out + "4"], capture_output=True,
                       text=True, env=env, timeout=300)
    check(q.returncode == 0 and "PNG copies of the charts skipped" in q.stderr, f"no skip message: {q.stderr}")
    names = os.listdir(out + "4")
    check(not any(n.endswith(".png") for n in names) and "zingg.svg" in names and "index.html" in names,
          f"without rsvg-convert: {names}")
    run("report", os.path.join(d, "r.json"), "--out", out + "5", "--no-png", expect=0)
    check(not any(n.endswith(".png") for n in os.listdir(out + "5")), "--no-png wrote PNGs")


def test_report_clumps():
    # clump results among the report's inputs: not a series; each clump belongs to its particle (source, name)
    d = os.path.join(WORK, "rc")
    os.makedirs(d)
    run(*FAST[:3], "1,2,3,4,5,6", *FAST[4:], "--json", os.path.join(d, "r.json"), expect=0)
    run("clump", SAMPLE, "--labels", "2,4,7", "--method", "favier", "--spheres", "3", "--no-quality", "--jsonl",
        os.path.join(d, "c.jsonl"), "--json", os.path.join(d, "c.json"), expect=0)
    out = os.path.join(d, "report")
    p = run("report", os.path.join(d, "r.json"), os.path.join(d, "c.jsonl"), "--out", out, expect=0)
    check("6 particles in 1 series, 2 with a clump" in p.stderr, f"unexpected stderr: {p.stderr}")
    check("1 clump results match no particle" in p.stderr, f"label 7 has no particle: {p.stderr}")
    html = open(os.path.join(out, "index.html")).read()
    clumps = json.load(open(os.path.join(d, "c.json")))["particles"]
    rows = re.findall(r'<tr id="p(\d+)" data-shape="([^"]*)"', html)
    check(len(rows) == 6, f"{len(rows)} table rows")
    for i, shape in rows:
        d_shape = json.loads(shape.replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))
        name = d_shape["label"].rsplit("[", 1)[1].rstrip("]")
        expected = [c["clump"]["xyzr"] for c in clumps if c["particle"] == name]
        check(d_shape.get("clump") == (expected[0] if expected else None), f"{name}: clump {d_shape.get('clump')}")
    check(html.count(">3 spheres</td>") == 2, "the clump column")
    # the one-particle document of `clump --json` works too, and gives the same page
    run("clump", SAMPLE, "--labels", "2", "--method", "favier", "--spheres", "3", "--no-quality", "--json",
        os.path.join(d, "c2.json"), expect=0)
    p = run("report", os.path.join(d, "r.json"), os.path.join(d, "c2.json"), "--out", out + "2", "--no-png", expect=0)
    check("1 with a clump" in p.stderr, f"{p.stderr}")
    run("report", os.path.join(d, "c.jsonl"), "--out", out + "3", expect=2)  # clumps alone: nothing to report
    # a particle's own "clump" entry (merged by a script) is drawn too, and wins over clump results
    doc = json.load(open(os.path.join(d, "r.json")))
    own = [[0.5, 0.5, 0.5, 0.1], [0.6, 0.5, 0.5, 0.1]]
    doc["particles"][1]["clump"] = {"xyzr": own}
    with open(os.path.join(d, "merged.json"), "w") as f:
        json.dump(doc, f)
    run("report", os.path.join(d, "merged.json"), os.path.join(d, "c.jsonl"), "--out", out + "4", "--no-png", expect=0)
    html = open(os.path.join(out + "4", "index.html")).read()
    check("&quot;clump&quot;:[[0.5,0.5,0.5,0.1],[0.6,0.5,0.5,0.1]]" in html, "the particle's own clump is not drawn")


if __name__ == "__main__":
    sys.exit(t.main(globals()))
