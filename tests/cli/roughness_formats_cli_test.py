"""End-to-end tests of the instrument height formats (docs/roughness.md "Readers and writers"): `grainshape
roughness` on each sample, `--channel`, `grainshape formats`, `grainshape convert FILE OUT.x3p`, and truncated
files. One ctest test per case.

usage: roughness_formats_cli_test.py BINARY DATA_DIR WORK_DIR CASE — the helpers and exit codes of cli_test.py.
"""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test as t  # noqa: E402  (reads BINARY, DATA, WORK from sys.argv like this script)

check, close, run, one_error_line = t.check, t.close, t.run, t.one_error_line
WORK = t.WORK
LOCAL = os.path.join(t.DATA, "roughness", "formats")
SHARED = os.path.join(t.SHARED, "roughness", "formats") if t.SHARED else ""


def roughness_json(*args, expect=0):
    p = run("roughness", *args, expect=expect)
    try:
        return json.loads(p.stdout), p
    except json.JSONDecodeError as e:
        raise t.Failure(f"stdout is not JSON ({e}):\n{p.stdout}")


def shared_or_skip(name):
    path = os.path.join(SHARED, name) if SHARED else ""
    if not path or not os.path.exists(path):
        print(f"skipped: shared data {path or '(GRAINSHAPE_SHARED_DATA_DIR unset)'} absent")
        sys.exit(t.SKIP)
    return path


def test_roughness_formats_local():
    # Every small sample, in one run: one areal or profile entry each, heights in metres, the format named.
    expected = {"al3d-1.al3d": ("Alicona AL3D", 200, 296), "tmd-1.tmd": ("TrueMap TMD", 300, 300),
                "nms-1.nms": ("NanoFocus NMS", 512, 512), "gwyddion-export-german.txt": ("Gwyddion text export", 3, 4)}
    files = [os.path.join(LOCAL, n) for n in expected] + [os.path.join(LOCAL, "hfm-1.hfm")]
    doc, p = roughness_json("--form", "mean", *files)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    check(len(doc["surfaces"]) == len(files), "one entry per file")
    for s, (name, (fmt, cols, rows)) in zip(doc["surfaces"], expected.items()):
        check(s["metadata"]["format"] == fmt, f"{name}: format {s['metadata']}")
        check(s["cols"] == cols and s["rows"] == rows, f"{name}: {s['cols']} x {s['rows']}")
        check(s["units"] == "m", f"{name}: units {s['units']}")
    al3d = doc["surfaces"][0]
    close(al3d["parameters"]["Sq"], 7.688265843362921e-06, 1e-15, "AL3D Sq (SurfaceTopography 7.688266e-06)")
    check(al3d["metadata"]["vendor"] == "Alicona", "AL3D vendor")
    hfm = doc["surfaces"][-1]
    check(hfm["kind"] == "profile" and hfm["points"] == 9600, f"hfm: {hfm['kind']}")


def test_roughness_channels():
    di = shared_or_skip("di-1.di")
    doc, _ = roughness_json(di)
    m = doc["surfaces"][0]["metadata"]
    check(m["channels"] == ["Height", "Height", "Phase", "AmplitudeError"], f"channels {m}")
    check(m["instrument"] == "Dimension V" and m["vendor"] == "Bruker", f"instrument {m}")
    doc, _ = roughness_json("--channel", "2", di)
    m = doc["surfaces"][0]["metadata"]
    check(m["channel"] == "Phase" and m["channel_index"] == 2 and "value_unit" in m, f"--channel 2: {m}")
    doc, _ = roughness_json("--channel", "amplitudeerror", di)
    check(doc["surfaces"][0]["metadata"]["channel_index"] == 3, "--channel by name, any case")
    doc, p = roughness_json("--channel", "Friction", di, expect=2)
    line = one_error_line(p, di)
    check("no channel 'Friction' (channels: 0 Height, 1 Height, 2 Phase, 3 AmplitudeError)" in line, line)


def test_roughness_formats_listed():
    p = run("formats", expect=0)
    rows = {line.split()[0]: line for line in p.stdout.splitlines() if line.split()}
    for name in ("al3d", "plu", "sur", "nms", "frt", "nanoscope", "mi", "opd", "opdx", "gwy", "tmd", "hfm", "gwyddion-text"):
        check(name in rows and " yes " in rows[name], f"{name} not listed as read:\n{p.stdout}")
    for name in ("mnt", "datx", "vk4", "lext"):
        check(name in rows and "not read:" in rows[name], f"{name} not listed as refused:\n{p.stdout}")


def test_roughness_text_step():
    bare = os.path.join(WORK, "bare.txt")
    with open(bare, "w") as f:
        f.write("1 2 3 4\n2 3 4 5\n3 4 5 7\n")
    doc, p = roughness_json(bare, expect=2)
    check("no sampling step" in one_error_line(p, bare), "a matrix without a step is refused")
    doc, _ = roughness_json("--dx", "0.5", "--units", "um", "--form", "none", bare)
    s = doc["surfaces"][0]
    check(s["dx"] == 0.5 and s["dy"] == 0.5 and s["units"] == "um", f"--dx: {s['dx']} {s['dy']} {s['units']}")
    run("roughness", "--dy", "1", bare, expect=1)


def test_convert_height_to_x3p():
    src = os.path.join(LOCAL, "al3d-1.al3d")
    out = os.path.join(WORK, "al3d.x3p")
    p = run("convert", src, out, expect=0)
    check("200 x 296 map" in p.stderr, f"summary line: {p.stderr}")
    a, _ = roughness_json("--form", "none", src)
    b, _ = roughness_json("--form", "none", out)
    for k in ("Sa", "Sq", "Sdq", "Sp", "Sv"):
        check(a["surfaces"][0]["parameters"][k] == b["surfaces"][0]["parameters"][k], f"{k} changed by X3P")
    check(b["surfaces"][0]["metadata"]["vendor"] == "Alicona", f"Record2: {b['surfaces'][0]['metadata']}")
    p = run("convert", src, os.path.join(WORK, "al3d.stl"), expect=1)
    one_error_line(p, src)
    # Zip-based meshes (3MF) are not taken for X3P height data: convert still writes them as meshes.
    mesh = os.path.join(t.DATA, "readers", "materials_components.3mf")
    p = run("convert", mesh, os.path.join(WORK, "mesh.stl"), expect=0)
    check("24 V, 36 F" in p.stderr, f"3MF convert: {p.stderr}")


def test_convert_channel_to_x3p():
    di = shared_or_skip("di-1.di")
    run("convert", "--channel", "1", di, os.path.join(WORK, "h1.x3p"), expect=0)
    p = run("convert", "--channel", "Phase", di, os.path.join(WORK, "phase.x3p"), expect=2)
    line = one_error_line(p, di)
    check("not heights" in line, line)


def test_roughness_truncated_formats():
    # A cut copy of each binary sample: exit 2, one line naming the file, no crash.
    for name in ("al3d-1.al3d", "tmd-1.tmd", "nms-1.nms"):
        with open(os.path.join(LOCAL, name), "rb") as f:
            data = f.read()
        for cut in (10, len(data) // 3):
            path = os.path.join(WORK, f"cut{cut}_{name}")
            with open(path, "wb") as f:
                f.write(data[:cut])
            doc, p = roughness_json(path, expect=2)
            one_error_line(p, path)
            check(doc["surfaces"] == [] and doc["errors"][0]["source"] == path, f"errors: {doc['errors']}")
    refused = shared_or_skip("mnt-1.mnt")
    doc, p = roughness_json(refused, expect=2)
    check("MountainsMap" in one_error_line(p, refused), "MNT refusal names the format")


if __name__ == "__main__":
    sys.exit(t.main(globals()))
