"""The report page in a real browser: headless Chromium (Debian `chromium`) opens DIR/index.html, and the
test fails on any script error or console error the page recorded, when the 3-D canvas drew nothing, and
when the screenshot shows no chart where the charts are.

usage: report_browser_test.py BINARY DATA_DIR WORK_DIR CASE — the helpers and exit codes of cli_test.py.
"""

import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test as t  # noqa: E402

check, run = t.check, t.run
WORK = t.WORK
SAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "images", "synthetic_sample.mhd")
GRAIN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "grains", "rock_001.ply")


def chromium(*args):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("chromium not installed: skipped")
        sys.exit(t.SKIP)
    return subprocess.run([exe, "--headless", "--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                           "--disable-dev-shm-usage", "--virtual-time-budget=8000", *args],
                          capture_output=True, text=True, timeout=180)


def test_report_in_browser():
    d = os.path.join(WORK, "r")
    os.makedirs(d)
    run("characterise", SAMPLE, "--labels", "1,2,3,4,5,6,7,8", "--no-inscribed-sphere", "--no-roundness", "--json",
        os.path.join(d, "sample.json"), expect=0)
    run("characterise", GRAIN, "--json", os.path.join(d, "rock.json"), expect=0)
    # the clumps of two grains, drawn in their 3-D views
    run("clump", SAMPLE, "--labels", "2,3", "--method", "favier", "--spheres", "4", "--no-quality", "--jsonl",
        os.path.join(d, "clumps.jsonl"), "--json", os.path.join(d, "clumps.json"), expect=0)
    out = os.path.join(d, "report")
    run("report", os.path.join(d, "sample.json"), os.path.join(d, "rock.json"), os.path.join(d, "clumps.jsonl"), "--out",
        out, expect=0)
    page = "file://" + os.path.abspath(os.path.join(out, "index.html"))
    p = chromium("--window-size=1300,1800", "--dump-dom", page)
    body = re.search(r"<body[^>]*>", p.stdout)
    check(body is not None, f"no page body: {p.stdout[:500]} {p.stderr[-2000:]}")
    body = body.group(0)
    check('data-ready="yes"' in body, f"the page script did not finish: {body}")
    check("data-errors" not in body, f"the page recorded errors: {body}")
    pixels = int(re.search(r'data-canvas-pixels="(\d+)"', body).group(1))
    check(pixels > 2000, f"the 3-D view drew {pixels} pixels")
    check(p.stdout.count("<tr id=\"p") == 9, "the particle table does not have 9 rows")
    check(p.stdout.count("<figure") == 14, "not 14 charts on the page (histograms, diagrams, grading, box plots)")
    # the first particle with a clump (label 2) was drawn with and without its spheres: they changed pixels
    spheres = re.search(r'data-clump-spheres="(\d+)"', body)
    check(spheres is not None and spheres.group(1) == "4", f"no clump of 4 spheres drawn: {body}")
    changed = int(re.search(r'data-clump-pixels="(\d+)"', body).group(1))
    check(changed > 500, f"the clump changed {changed} pixels of the 3-D view")
    shot = os.path.join(d, "shot.png")
    chromium("--window-size=1300,1800", f"--screenshot={shot}", page)
    check(os.path.exists(shot), "no screenshot")
    try:
        import matplotlib.image as mpimg  # Debian python3-matplotlib (scripts/setup)
    except ImportError:
        return
    img = mpimg.imread(shot)
    h, w = img.shape[0], img.shape[1]
    # The charts follow the two tables: the lower half of the first screen holds them; they must not be blank.
    region = img[h // 3: h, :, :3]
    dark = (region.sum(axis=2) < 2.4).sum()
    check(dark > 5000, f"the screenshot shows {dark} non-background pixels where the charts are")


if __name__ == "__main__":
    sys.exit(t.main(globals()))
