"""End-to-end tests of the grainshape command-line tool: one ctest test per case.

usage: cli_test.py BINARY DATA_DIR WORK_DIR CASE
Exit 0 = pass, 1 = fail, 4 = skipped (optional test data absent). Only the Python standard library.
"""

import json
import math
import os
import shutil
import subprocess
import sys

SKIP = 4

BINARY, DATA, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
CLI_DATA = os.path.join(DATA, "cli")
CUBE = os.path.join(CLI_DATA, "cube.obj")
OPEN_CUBE = os.path.join(CLI_DATA, "open_cube.obj")
TWO_CUBES = os.path.join(CLI_DATA, "two_cubes.obj")
TRUNCATED = os.path.join(CLI_DATA, "truncated.stl")
CORPUS_TRUNCATED = os.path.join(DATA, "bad", "truncated_binary.stl")

# The keys of every successfully analysed valid solid, in document order (docs/cli.md).
PARTICLE_KEYS = [
    "source", "name", "vertices", "faces", "closed", "manifold", "oriented", "outward", "components",
    "genus", "euler_characteristic", "boundary_edges", "non_manifold_edges", "degenerate_faces",
    "duplicate_vertices", "duplicate_faces", "self_intersections", "bbox", "volume", "surface_area",
    "centroid", "inertia_tensor", "principal_inertia", "principal_axes", "hull_volume", "hull_area",
    "convexity",
]


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def close(actual, expected, tol, what):
    check(isinstance(actual, (int, float)) and math.isfinite(actual) and abs(actual - expected) <= tol,
          f"{what}: expected {expected} ± {tol}, got {actual!r}")


def run(*args, expect):
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=300)
    shown = " ".join(["grainshape", *args])
    check(p.returncode == expect,
          f"`{shown}` exited with {p.returncode}, expected {expect}\n"
          f"--- stdout\n{p.stdout}\n--- stderr\n{p.stderr}")
    return p


def info_json(*args, expect=0):
    p = run("info", *args, expect=expect)
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        raise Failure(f"stdout is not JSON ({e}):\n{p.stdout}")
    check(isinstance(doc.get("grainshape_version"), str), "no grainshape_version")
    check(isinstance(doc.get("particles"), list), "no particles list")
    check(isinstance(doc.get("errors"), list), "no errors list")
    return doc, p


def stderr_lines(p):
    return [line for line in p.stderr.splitlines() if line.strip()]


def one_error_line(p, path):
    lines = stderr_lines(p)
    check(len(lines) == 1, f"expected one line on stderr, got {len(lines)}:\n{p.stderr}")
    line = lines[0]
    check(line.startswith("grainshape: "), f"error line does not start with 'grainshape: ': {line}")
    check(line.count(path) == 1, f"error line should name {path} exactly once: {line}")
    check("Traceback" not in p.stderr and "terminate called" not in p.stderr, "crash on stderr")
    return line


def check_unit_cube(q, density=1.0):
    missing = [k for k in PARTICLE_KEYS if k not in q]
    check(not missing, f"missing keys {missing} in {q}")
    order = [k for k in q if k in PARTICLE_KEYS]
    check(order == PARTICLE_KEYS, f"keys out of order: {order}")
    check(q["vertices"] == 8 and q["faces"] == 12, f"8 V / 12 F expected: {q['vertices']} / {q['faces']}")
    for flag in ("closed", "manifold", "oriented", "outward"):
        check(q[flag] is True, f"{flag} should be true")
    check(q["components"] == 1, "one component")
    check(q["genus"] == 0, f"genus 0 expected, got {q['genus']}")
    check(q["euler_characteristic"] == 2, "Euler characteristic 2")
    for k in ("boundary_edges", "non_manifold_edges", "degenerate_faces", "duplicate_vertices",
              "duplicate_faces"):
        check(q[k] == 0, f"{k} should be 0, got {q[k]}")
    check(q["bbox"] == {"min": [0, 0, 0], "max": [1, 1, 1]}, f"bbox {q['bbox']}")
    close(q["volume"], 1.0, 1e-12, "volume")
    close(q["surface_area"], 6.0, 1e-12, "surface_area")
    for i in range(3):
        close(q["centroid"][i], 0.5, 1e-12, f"centroid[{i}]")
        close(q["principal_inertia"][i], density / 6, 1e-12, f"principal_inertia[{i}]")
        for j in range(3):
            close(q["inertia_tensor"][i][j], density / 6 if i == j else 0.0, 1e-12, f"inertia_tensor[{i}][{j}]")
    axes = q["principal_axes"]
    check(len(axes) == 3 and all(len(a) == 3 for a in axes), "principal_axes is 3x3")
    close(q["hull_volume"], 1.0, 1e-12, "hull_volume")
    close(q["hull_area"], 6.0, 1e-12, "hull_area")
    close(q["convexity"], 1.0, 1e-12, "convexity")
    check("error" not in q, f"unexpected error: {q.get('error')}")


# ---------------------------------------------------------------------------------------------- cases

def test_version():
    p = run("--version", expect=0)
    check(p.stdout.startswith("grainshape "), f"--version printed {p.stdout!r}")


def test_formats():
    for args in (["--formats"], ["formats"]):
        p = run(*args, expect=0)
        first = {line.split()[0] for line in p.stdout.splitlines()[1:] if line.split()}
        for ext in ("stl", "obj", "ply", "off"):
            check(ext in first, f"`grainshape {' '.join(args)}` does not list {ext}:\n{p.stdout}")
        check(p.stdout.splitlines()[0].split()[:5] == ["extension", "read", "write", "double", "backend"],
              "table header")


def test_info_cube():
    doc, p = info_json(CUBE)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    check(len(doc["particles"]) == 1, "one particle")
    q = doc["particles"][0]
    check_unit_cube(q)
    check(q["source"] == CUBE, f"source {q['source']}")
    check(q["self_intersections"] == 0, f"self_intersections {q['self_intersections']}")
    check("repair" not in q, "no repair report without --repair")
    lines = stderr_lines(p)
    check(len(lines) == 1 and "cube.obj" in lines[0] and "closed" in lines[0] and "genus 0" in lines[0],
          f"summary line: {p.stderr}")


def test_info_exact_density():
    doc, _ = info_json("--exact", "--density", "2", CUBE)
    q = doc["particles"][0]
    check_unit_cube(q, density=2.0)
    close(q["mass"], 2.0, 1e-12, "mass")


def test_info_json_file():
    out = os.path.join(WORK, "report.json")
    p = run("info", "--no-self-intersections", "--json", out, CUBE, expect=0)
    check(p.stdout == "", f"stdout should be empty with --json: {p.stdout!r}")
    with open(out) as f:
        doc = json.load(f)
    q = doc["particles"][0]
    check_unit_cube(q)
    check(q["self_intersections"] is None, "self_intersections is null when not computed")


def test_info_open_mesh():
    doc, p = info_json(OPEN_CUBE)
    check(doc["errors"] == [], "an open mesh is reported, not an error")
    q = doc["particles"][0]
    check(q["closed"] is False and q["valid_solid"] is False, "open cube is not a valid solid")
    check(q["boundary_edges"] == 4, f"4 boundary edges, got {q['boundary_edges']}")
    check(q["genus"] is None, "genus undefined for an open surface")
    check("volume" not in q and "convexity" not in q, "no mass properties for an open surface")
    check(q["problems"], "problems explain why")
    check("not a valid solid" in p.stderr, f"summary line: {p.stderr}")


def test_info_repair():
    doc, _ = info_json("--repair", OPEN_CUBE)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    check(len(doc["particles"]) == 1, "one component after repair")
    q = doc["particles"][0]
    check(q["closed"] is True and q["valid_solid"] is True, "repaired cube is closed")
    close(q["volume"], 1.0, 1e-12, "volume after filling the hole")
    close(q["convexity"], 1.0, 1e-12, "convexity after filling the hole")
    check(q["repair"]["filled_holes"] == 1, f"repair report: {q['repair']}")


def test_info_multi_particle():
    doc, p = info_json(TWO_CUBES)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    ps = doc["particles"]
    check(len(ps) == 2, f"two particles expected, got {len(ps)}")
    volumes = sorted(q["volume"] for q in ps)
    close(volumes[0], 1.0, 1e-12, "small cube volume")
    close(volumes[1], 8.0, 1e-11, "big cube volume")
    check(len(stderr_lines(p)) == 2, "one summary line per particle")


def test_missing_file():
    missing = os.path.join(WORK, "no_such_file.stl")
    doc, p = info_json(missing, expect=2)
    one_error_line(p, missing)
    check(doc["particles"] == [] and len(doc["errors"]) == 1, "one error entry")
    check(doc["errors"][0]["source"] == missing and missing in doc["errors"][0]["message"], "error names file")


def test_bad_file():
    doc, p = info_json(TRUNCATED, expect=2)
    one_error_line(p, TRUNCATED)
    check(len(doc["errors"]) == 1 and doc["errors"][0]["source"] == TRUNCATED, "error entry")


def test_bad_corpus_file():
    if not os.path.exists(CORPUS_TRUNCATED):
        print(f"skipped: {CORPUS_TRUNCATED} absent")
        sys.exit(SKIP)
    doc, p = info_json(CORPUS_TRUNCATED, expect=2)
    one_error_line(p, CORPUS_TRUNCATED)
    check(len(doc["errors"]) == 1, "error entry")


def test_batch():
    missing = os.path.join(WORK, "missing.obj")
    doc, p = info_json(CUBE, missing, TRUNCATED, expect=2)
    check(len(doc["particles"]) == 1, "the good file is still reported")
    check_unit_cube(doc["particles"][0])
    sources = [e["source"] for e in doc["errors"]]
    check(sources == [missing, TRUNCATED], f"errors for both bad files: {doc['errors']}")
    lines = stderr_lines(p)
    check(len(lines) == 3, f"one summary + two error lines:\n{p.stderr}")


def test_usage_errors():
    run(expect=1)
    run("info", expect=1)
    run("frobnicate", CUBE, expect=1)
    run("info", "--bogus", CUBE, expect=1)
    run("info", "--density", "-1", CUBE, expect=1)
    run("info", "--density", "abc", CUBE, expect=1)
    run("convert", CUBE, expect=1)
    run("convert", "--ascii", "--binary", CUBE, os.path.join(WORK, "x.ply"), expect=1)
    run("--help", expect=0)


def test_convert_roundtrip():
    for encoding in ("--binary", "--ascii"):
        ply = os.path.join(WORK, f"cube{encoding[1:]}.ply")
        obj = os.path.join(WORK, f"cube{encoding[1:]}.obj")
        run("convert", encoding, CUBE, ply, expect=0)
        with open(ply, "rb") as f:
            head = f.read(40)
        check(head.startswith(b"ply"), "PLY magic")
        want = b"format ascii" if encoding == "--ascii" else b"format binary"
        check(want in head, f"{encoding}: PLY header {head!r}")
        run("convert", ply, obj, expect=0)
        doc, _ = info_json(obj)
        check_unit_cube(doc["particles"][0])


def test_convert_repair():
    out = os.path.join(WORK, "repaired.off")
    run("convert", "--repair", OPEN_CUBE, out, expect=0)
    doc, _ = info_json(out)
    q = doc["particles"][0]
    check(q["closed"] is True, "repaired and closed")
    close(q["volume"], 1.0, 1e-12, "volume")


def test_convert_errors():
    missing = os.path.join(WORK, "missing.ply")
    one_error_line(run("convert", missing, os.path.join(WORK, "out.obj"), expect=2), missing)
    bad_out = os.path.join(WORK, "out.unknown_extension")
    one_error_line(run("convert", CUBE, bad_out, expect=2), bad_out)


READERS = os.path.join(DATA, "readers")  # scripts/make_reader_data.py


def test_readers_convert():
    # Formats we read ourselves and write through assimp: the unit cube's corners are exact in float.
    for ext in ("glb", "gltf", "3mf"):
        out = os.path.join(WORK, "cube." + ext)
        run("convert", CUBE, out, expect=0)
        doc, _ = info_json(out)
        check(len(doc["particles"]) == 1, f"{ext}: one particle")
        check_unit_cube(doc["particles"][0])
    # What real exporters write, converted to OBJ and read back.
    for name in ("vcg_extra_values.ply", "continuation.obj", "dangling_normals.obj"):
        out = os.path.join(WORK, name + ".obj")
        run("convert", os.path.join(READERS, name), out, expect=0)
        doc, _ = info_json(out)
        check_unit_cube(doc["particles"][0])
    out = os.path.join(WORK, "moved.ply")
    run("convert", os.path.join(READERS, "unpadded_json.glb"), out, expect=0)
    doc, _ = info_json(out)
    q = doc["particles"][0]
    close(q["volume"], 8.0, 1e-12, "unpadded GLB volume")
    check(q["bbox"] == {"min": [10, 20, 30], "max": [12, 22, 32]}, f"bbox {q['bbox']}")
    doc, _ = info_json(os.path.join(READERS, "materials_components.3mf"))
    check([p["name"] for p in doc["particles"]] == ["cube", "pair"], f"3MF particles {doc['particles']}")
    close(doc["particles"][1]["volume"], 16.0, 1e-12, "3MF component pair volume")


def test_readers_warnings():
    ply = os.path.join(READERS, "vcg_extra_values.ply")
    doc, p = info_json(ply)
    warnings = [line for line in stderr_lines(p) if line.startswith("grainshape: warning: ")]
    check(len(warnings) == 2 and all(f"warning: {ply}: ASCII PLY: " in w for w in warnings),
          f"two PLY warnings expected:\n{p.stderr}")
    check_unit_cube(doc["particles"][0])
    obj = os.path.join(READERS, "dangling_normals.obj")
    p = run("convert", obj, os.path.join(WORK, "d.ply"), expect=0)
    check(f"warning: {obj}: OBJ: 36 face corners refer to normals (vn) never defined" in p.stderr, p.stderr)
    # A symlink loop is named as such.
    a, b = os.path.join(WORK, "a.stl"), os.path.join(WORK, "b.stl")
    os.symlink(b, a)
    os.symlink(a, b)
    doc, p = info_json(a, expect=2)
    line = one_error_line(p, a)
    check("symlink loop" in line, f"symlink loop not named: {line}")


# ------------------------------------------------------------------------------------- characterise

# The keys characterise adds after "convexity", in document order (docs/cli.md).
FORM_KEYS = ["obb", "ellipsoid", "bounding_sphere", "inscribed_sphere", "orientation_tensor",
             "sphericity_wadell", "form"]


def characterise_json(*args, expect=0):
    p = run("characterise", *args, expect=expect)
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        raise Failure(f"stdout is not JSON ({e}):\n{p.stdout}")
    check(isinstance(doc.get("particles"), list), "no particles list")
    return doc, p


def check_form_entry(f, what):
    for family, keys in (("zingg", ["flatness", "elongation", "class"]),
                         ("kong_fonseca", ["flatness", "elongation"]),
                         ("potticary", ["flatness", "elongation", "compactness"]),
                         ("angelidakis", ["flatness", "elongation", "compactness", "class"])):
        check(family in f and list(f[family]) == keys, f"{what}: {family} keys {f.get(family)}")
    for k in ("krumbein_sphericity", "max_projection_sphericity", "effective_form", "sneed_folk_class"):
        check(k in f, f"{what}: no {k}")
    a = f["angelidakis"]
    close(a["flatness"] + a["elongation"] + a["compactness"], 1.0, 1e-12, f"{what}: Angelidakis indices sum")


def test_characterise_cube():
    doc, p = characterise_json(CUBE)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    q = doc["particles"][0]
    check_unit_cube(q)  # everything info reports, unchanged
    order = [k for k in q if k in FORM_KEYS]
    check(order == FORM_KEYS, f"characterise keys out of order: {order}")
    check(list(q).index("obb") > list(q).index("convexity"), "form keys come after convexity")
    box = q["obb"]["min_volume"]
    check(list(box) == ["center", "axes", "dimensions", "volume", "optimality_gap"], f"obb keys {list(box)}")
    check(box["optimality_gap"] == 0, "a cube's min_volume box is proven optimal")
    for i in range(3):
        close(box["dimensions"][i], 1.0, 1e-9, f"obb min_volume dimensions[{i}]")
        close(box["center"][i], 0.5, 1e-9, f"obb min_volume center[{i}]")
    close(box["volume"], 1.0, 1e-9, "obb min_volume volume")
    close(q["sphericity_wadell"], 0.805996, 5e-7, "sphericity_wadell")
    close(q["sphericity_wadell"], (math.pi / 6) ** (1 / 3), 1e-12, "sphericity_wadell = (π/6)^(1/3)")
    close(q["bounding_sphere"]["radius"], math.sqrt(3) / 2, 1e-9, "bounding sphere radius")
    close(q["inscribed_sphere"]["radius"], 0.5, 1e-9, "inscribed sphere radius")
    check(isinstance(q["inscribed_sphere"]["method"], str), "inscribed sphere method")
    ot = q["orientation_tensor"]
    check(list(ot) == ["eigenvalues", "eigenvectors", "compactness", "flatness", "elongation"], f"tensor keys {list(ot)}")
    for i in range(3):
        close(ot["eigenvalues"][i], 1 / 3, 1e-12, f"orientation tensor eigenvalue {i}")
    close(ot["compactness"], 1.0, 1e-12, "orientation tensor compactness")
    check(list(q["form"]) == ["min_volume"], f"default dimension source: {list(q['form'])}")
    f = q["form"]["min_volume"]
    check_form_entry(f, "min_volume")
    check(f["angelidakis"]["class"] == "compact", f"Angelidakis class {f['angelidakis']['class']}")
    check(f["zingg"]["class"] == "spheroid", f"Zingg class {f['zingg']['class']}")
    check(f["sneed_folk_class"] == "C", f"Sneed & Folk class {f['sneed_folk_class']}")
    close(f["max_projection_sphericity"], 1.0, 1e-9, "max projection sphericity")
    lines = stderr_lines(p)
    check(len(lines) == 1 and "sphericity 0.805996" in lines[0] and "compact" in lines[0], f"summary: {p.stderr}")


def test_characterise_methods():
    doc, _ = characterise_json("--no-self-intersections", "--obb", "all", "--ellipsoid", "all",
                               "--dims", "min_volume,lsq,ellipsoid_inertia,aabb", CUBE)
    q = doc["particles"][0]
    boxes = ["aabb", "pca", "inertia", "cgal", "min_volume", "min_area", "min_edge_sum"]
    check(list(q["obb"]) == boxes, f"obb methods {list(q['obb'])}")
    check(list(q["ellipsoid"]) == ["lsq", "inertia", "mvee"], f"ellipsoid methods {list(q['ellipsoid'])}")
    for m, b in q["obb"].items():
        if "error" in b:
            continue
        for i in range(3):
            close(b["dimensions"][i], 1.0, 1e-6, f"obb {m} dimensions[{i}]")
    close(q["obb"]["aabb"]["volume"], 1.0, 1e-12, "aabb volume")
    for m in boxes:
        check(("optimality_gap" in q["obb"][m]) == m.startswith("min_"), f"obb {m} optimality_gap only for exact methods")
    for m, e in q["ellipsoid"].items():
        if "error" in e:
            check(isinstance(e["error"], str) and e["error"], f"ellipsoid {m} error message")
            continue
        check(list(e) == ["center", "axes", "dimensions", "residual"], f"ellipsoid {m} keys {list(e)}")
        d = e["dimensions"]
        check(0 < d[0] <= d[1] <= d[2], f"ellipsoid {m} dimensions sorted: {d}")
        # Full axis lengths: a cube's ellipsoids are about as long as the cube (semi-axes would be ~0.5).
        check(0.9 < d[0] and d[2] < 2.0, f"ellipsoid {m}: dimensions {d} are not full axis lengths")
    check(list(q["form"]) == ["min_volume", "ellipsoid_lsq", "ellipsoid_inertia", "aabb"],
          f"form sources {list(q['form'])}")
    for name, f in q["form"].items():
        if "error" not in f:
            check_form_entry(f, name)
    # A failed method is recorded, not an error of the run.
    check(doc["errors"] == [], f"errors: {doc['errors']}")


def test_characterise_csv():
    import csv
    out_json = os.path.join(WORK, "form.json")
    out_csv = os.path.join(WORK, "form.csv")
    p = run("characterise", "--no-inscribed-sphere", "--dims", "min_volume,aabb", "--json", out_json,
            "--csv", out_csv, CUBE, TWO_CUBES, expect=0)
    check(p.stdout == "", f"stdout should be empty with --json: {p.stdout!r}")
    with open(out_json) as f:
        doc = json.load(f)
    with open(out_csv, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    check(len(body) == 3, f"one row per particle: {len(body)} rows")
    check(all(len(r) == len(header) for r in body), "every row has the header's columns")
    check(len(set(header)) == len(header), "column names are unique")
    for k in ("source", "name", "volume", "sphericity_wadell", "obb.min_volume.S", "obb.min_volume.L",
              "obb.min_volume.optimality_gap",
              "form.min_volume.angelidakis.class", "form.aabb.zingg.class", "form.min_volume.sneed_folk_class",
              "orientation_tensor.f1", "bounding_sphere.radius", "error"):
        check(k in header, f"CSV column {k} missing: {header}")
    check(not any(h.startswith("inscribed_sphere") for h in header), "--no-inscribed-sphere drops its columns")
    col = {h: i for i, h in enumerate(header)}
    for row, q in zip(body, doc["particles"]):
        check(row[col["source"]] == q["source"], "CSV source matches the JSON")
        close(float(row[col["volume"]]), q["volume"], 0, "CSV volume round-trips the JSON double")
        close(float(row[col["obb.min_volume.L"]]), q["obb"]["min_volume"]["dimensions"][2], 0, "CSV obb L")
        check(row[col["form.min_volume.angelidakis.class"]] == q["form"]["min_volume"]["angelidakis"]["class"],
              "CSV class matches the JSON")
        check(row[col["error"]] == "", "no error")
    close(float(body[0][col["sphericity_wadell"]]), 0.805996, 5e-7, "CSV sphericity of the unit cube")
    check(body[0][col["form.min_volume.angelidakis.class"]] == "compact", "unit cube is compact")
    # Stable column order: the same options give the same header.
    run("characterise", "--no-inscribed-sphere", "--dims", "min_volume,aabb", "--json", out_json,
        "--csv", out_csv, CUBE, expect=0)
    with open(out_csv, newline="") as f:
        check(next(csv.reader(f)) == header, "same options, same header")


def test_characterise_open_mesh():
    # An open surface still has a hull, boxes, a bounding sphere and an orientation tensor: they are reported,
    # marked from_vertices, and what needs the enclosed solid is listed in "skipped" (docs/form.md).
    doc, p = characterise_json("--obb", "aabb,inertia", OPEN_CUBE)
    check(doc["errors"] == [], "an open surface is reported, not an error")
    q = doc["particles"][0]
    check(q["from_vertices"] is True, "from_vertices")
    for k in ("volume", "convexity", "sphericity_wadell", "inscribed_sphere", "reoriented"):
        check(k not in q, f"no {k} without a closed surface")
    close(q["hull_volume"], 1.0, 1e-15, "hull of the open cube = the unit cube")
    close(q["hull_area"], 6.0, 1e-15, "hull area of the open cube")
    check(list(q["obb"]) == ["aabb", "min_volume"], f"no inertia box: {list(q['obb'])}")
    check(q["obb"]["aabb"]["dimensions"] == [1, 1, 1], f"aabb exact: {q['obb']['aabb']}")
    for i in range(3):
        close(q["obb"]["min_volume"]["dimensions"][i], 1.0, 1e-12, f"min_volume dimensions[{i}]")
    close(q["bounding_sphere"]["radius"], math.sqrt(3) / 2, 1e-15, "bounding sphere of the unit cube's corners")
    # Five unit faces: two along x, two along y, one along z.
    ev = q["orientation_tensor"]["eigenvalues"]
    for got, want in zip(ev, (0.4, 0.4, 0.2)):
        close(got, want, 1e-15, "orientation tensor of the five faces")
    check(q["form"]["min_volume"]["angelidakis"]["class"] == "compact", "open cube's box is compact")
    skipped = [s["quantity"] for s in q["skipped"]]
    for k in ("mass_properties", "convexity", "sphericity_wadell", "inscribed_sphere", "obb.inertia"):
        check(k in skipped, f"{k} listed as skipped: {skipped}")
    check(all("open (4 boundary edges)" in s["reason"] for s in q["skipped"]), f"reasons {q['skipped']}")
    check("form from the vertices only" in p.stderr, f"summary: {p.stderr}")
    # --strict: nothing from the vertices, as before.
    doc, _ = characterise_json("--strict", OPEN_CUBE)
    q = doc["particles"][0]
    check(not any(k in q for k in FORM_KEYS + ["from_vertices", "skipped", "hull_volume"]), "--strict: no form")
    doc, _ = characterise_json("--repair", OPEN_CUBE)
    q = doc["particles"][0]
    for k in FORM_KEYS:
        check(k in q, f"{k} after --repair")
    check(q["from_vertices"] is False, "a repaired cube is a solid")
    check(q["form"]["min_volume"]["angelidakis"]["class"] == "compact", "repaired cube is compact")


def write_reversed(src, dst):
    """The OBJ src with every face's winding reversed (a b c -> a c b)."""
    with open(src) as f, open(dst, "w") as g:
        for line in f:
            w = line.split()
            g.write(f"f {w[1]} {w[3]} {w[2]}\n" if w and w[0] == "f" else line)


def test_characterise_inward():
    # A closed surface wound inward encloses the same solid as the outward one: every number is identical,
    # only the check results, "reoriented" and the source differ.
    sphere, inward = os.path.join(WORK, "sphere.obj"), os.path.join(WORK, "inward_sphere.obj")
    write_icosphere(sphere, 2)
    write_reversed(sphere, inward)
    args = ("--no-self-intersections", "--obb", "aabb,pca", "--ellipsoid", "lsq,mvee")
    (a, _), (b, p) = characterise_json(*args, sphere), characterise_json(*args, inward)
    qa, qb = a["particles"][0], b["particles"][0]
    check(qa["reoriented"] is False and qb["reoriented"] is True, "reoriented flag")
    check(qb["outward"] is False and qb["valid_solid"] is False, "the check still says inward")
    check("oriented inward (negative volume)" in qb["problems"], f"problems {qb.get('problems')}")
    check(qb["volume"] > 0 and qb["volume"] == qa["volume"], f"volume {qb['volume']} vs {qa['volume']}")
    same = {"source", "name", "outward", "valid_solid", "problems", "reoriented"}
    diff = [k for k in set(qa) | set(qb) if k not in same and qa.get(k) != qb.get(k)]
    check(not diff, f"inward and outward differ in {diff}")
    warnings = [l for l in stderr_lines(p) if l.startswith("grainshape: warning")]
    check(len(warnings) == 1 and "wound inward" in warnings[0] and "--strict" in warnings[0], f"stderr: {p.stderr}")
    # The CSV has the flag.
    out_csv = os.path.join(WORK, "inward.csv")
    run("characterise", "--no-self-intersections", "--csv", out_csv, sphere, inward, expect=0)
    import csv
    with open(out_csv, newline="") as f:
        rows = list(csv.reader(f))
    col = rows[0].index("reoriented")
    check([r[col] for r in rows[1:]] == ["false", "true"], f"CSV reoriented column: {[r[col] for r in rows[1:]]}")
    check(rows[1][rows[0].index("volume")] == rows[2][rows[0].index("volume")], "CSV volumes equal")
    # info: the enclosed solid's volume, and the unit cube's exact values.
    cube = os.path.join(WORK, "inward_cube.obj")
    write_reversed(CUBE, cube)
    doc, p = info_json(cube)
    q = doc["particles"][0]
    check(q["reoriented"] is True and q["outward"] is False, "info: reoriented, check result kept")
    close(q["volume"], 1.0, 0, "info: volume of the inward cube")
    close(q["convexity"], 1.0, 1e-15, "info: convexity of the inward cube")
    check("wound inward" in p.stderr, f"info warns: {p.stderr}")
    # --strict keeps the refusal: negative volume, no form.
    doc, p = info_json("--strict", cube)
    q = doc["particles"][0]
    check(q["reoriented"] is False, "--strict: not reoriented")
    close(q["volume"], -1.0, 0, "--strict: the signed volume")
    doc, p = characterise_json("--strict", inward)
    q = doc["particles"][0]
    check(not any(k in q for k in FORM_KEYS), "--strict: not characterised")
    check(q["volume"] < 0 and "form not characterised" in p.stderr, f"--strict summary: {p.stderr}")
    check("wound inward" not in p.stderr, "--strict: no reorientation warning")


def test_characterise_obb_budget():
    # A tessellated sphere is the exact box search's hard case: a tiny budget stops it with a valid box and
    # a positive proven gap; no budget proves the optimum (gap 0) and can only be smaller (docs/form.md).
    sphere = os.path.join(WORK, "budget_sphere.obj")
    write_icosphere(sphere, 3)
    boxes = []
    for budget in ("3000", "0"):
        doc, _ = characterise_json("--no-inscribed-sphere", "--obb-budget", budget, sphere)
        boxes.append(doc["particles"][0]["obb"]["min_volume"])
    cut, exact = boxes
    check(0 < cut["optimality_gap"] < 0.1, f"budget 3000: gap {cut['optimality_gap']}")
    check(exact["optimality_gap"] == 0, f"no budget: gap {exact['optimality_gap']}")
    check(exact["volume"] <= cut["volume"], "the proven optimum is no larger")
    check(cut["volume"] * (1 - cut["optimality_gap"]) <= exact["volume"] * (1 + 1e-12), "the bound holds")
    check(exact["volume"] <= 8.0, "inside the circumscribed cube of the unit sphere")


def test_characterise_usage_errors():
    run("characterise", expect=1)
    run("characterise", "--dims", "bogus", CUBE, expect=1)
    run("characterise", "--dims", "ellipsoid_min_volume", CUBE, expect=1)
    run("characterise", "--obb", "nope", CUBE, expect=1)
    run("characterise", "--ellipsoid", "min_volume", CUBE, expect=1)
    run("characterise", "--density", "0", CUBE, expect=1)
    run("characterise", "--obb-budget", "-1", CUBE, expect=1)
    run("characterise", "--obb-tolerance", "1", CUBE, expect=1)
    missing = os.path.join(WORK, "missing.obj")
    doc, p = characterise_json(missing, expect=2)
    one_error_line(p, missing)
    run("characterise", "--csv", os.path.join(WORK, "no_such_dir", "x.csv"), CUBE, expect=2)


# -------------------------------------------------------------------------------------------- clump

CLUMP_KEYS = ["method", "parameters", "spheres", "volume", "surface_area", "sphere_volume_sum",
              "centroid", "principal_moments", "particle_volume", "volume_error", "sphere_sum_volume_error",
              "inertia_errors", "centroid_offset", "volume_outside", "volume_uncovered", "symmetric_difference",
              "hausdorff", "hausdorff_particle_to_clump", "hausdorff_clump_to_particle", "equivalent_diameter",
              "particle_dimensions", "clump_dimensions", "particle_form", "clump_form"]


def clump_json(*args, expect=0):
    p = run("clump", *args, expect=expect)
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        raise Failure(f"stdout is not JSON ({e}):\n{p.stdout}")
    check(isinstance(doc.get("clump"), dict), f"no clump object: {doc}")
    return doc, p


def read_clump_csv(path):
    """x,y,z,r per line after '#' header lines (docs/clump.md); every radius positive."""
    spheres, header = [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                header.append(line)
                continue
            fields = [float(v) for v in line.replace(",", " ").split()]
            check(len(fields) == 4 and all(math.isfinite(v) for v in fields), f"bad clump line {line!r}")
            check(fields[3] > 0, f"radius must be positive: {line!r}")
            spheres.append(fields)
    return spheres, header


def read_obj(path):
    V, F = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "v":
                V.append([float(x) for x in t[1:4]])
            elif t and t[0] == "f":
                F.append([int(x.split("/")[0]) - 1 for x in t[1:]])
    return V, F


def test_clump_cube():
    out = os.path.join(WORK, "cube_clump.csv")
    doc, p = clump_json("--method", "edt", "--spheres", "10", "--out", out, CUBE)
    c = doc["clump"]
    check(doc["file"] == CUBE, f"file {doc.get('file')}")
    missing = [k for k in CLUMP_KEYS if k not in c]
    check(not missing, f"missing clump keys {missing}")
    check("seconds" not in c, "wall-clock seconds reported without --timing")
    check(c["method"] == "edt" and c["spheres"] == 10, f"method/spheres {c['method']} {c['spheres']}")
    timed, _ = clump_json("--method", "edt", "--spheres", "10", "--timing", CUBE)
    check(timed["clump"].get("seconds", -1) >= 0, "--timing reports the generator's seconds")
    close(c["particle_volume"], 1.0, 1e-12, "particle volume of the unit cube")
    # EDT keeps its spheres inside the particle: it loses volume, −31% on CLUMP's cube with 10 spheres.
    check(-0.6 < c["volume_error"] < 0, f"EDT volume error {c['volume_error']} outside (−0.6, 0)")
    check(c["volume_outside"] <= 0.02, f"EDT spheres should stay inside: outside {c['volume_outside']}")
    close(c["volume"], 1.0 + c["volume_error"], 1e-9, "volume = particle volume × (1 + error)")
    for key in ("particle_form", "clump_form"):
        f = c[key]
        check(list(f) == ["flatness", "elongation", "compactness", "class"], f"{key} keys {list(f)}")
        close(f["flatness"] + f["elongation"] + f["compactness"], 1.0, 1e-12, f"{key}: Angelidakis indices sum")
    close(c["particle_form"]["compactness"], 1.0, 1e-9, "unit cube compactness")
    check(c["particle_form"]["class"] == "compact", f"unit cube class {c['particle_form']['class']}")
    spheres, header = read_clump_csv(out)
    check(len(spheres) == 10, f"10 spheres in the CSV, got {len(spheres)}")
    check(any("method: edt" in h for h in header), f"method header: {header}")
    for x, y, z, r in spheres:
        check(all(-1e-9 <= v <= 1 + 1e-9 for v in (x, y, z)) and r <= 0.5 + 1e-9, f"sphere ({x},{y},{z},{r}) not in the cube")
    check("cube.obj" in p.stderr and "10 spheres" in p.stderr, f"summary line: {p.stderr}")


def test_clump_optimised():
    out_json = os.path.join(WORK, "clump.json")
    p = run("clump", "--spheres", "10", "--resolution", "48", "--json", out_json, CUBE, expect=0)
    check(p.stdout == "", f"stdout should be empty with --json: {p.stdout!r}")
    with open(out_json) as f:
        c = json.load(f)["clump"]
    check(c["method"] == "optimised", f"default method {c['method']}")
    # docs/clump.md: the optimised generator is within 5% volume and 10% moments with 10 spheres.
    check(abs(c["volume_error"]) <= 0.05, f"optimised volume error {c['volume_error']}")
    check(max(abs(e) for e in c["inertia_errors"]) <= 0.10, f"optimised moment errors {c['inertia_errors']}")
    # The greedy start alone (--restarts 0) and another k-means seed are accepted and still deterministic.
    runs = [clump_json("--spheres", "10", "--resolution", "48", "--restarts", r, "--kmeans-seed", seed, CUBE)[0]["clump"]
            for r, seed in (("0", "1"), ("2", "7"), ("2", "7"))]
    check(runs[1]["volume"] == runs[2]["volume"], "same seed, same clump")
    check(abs(runs[1]["volume_error"]) <= 0.05, f"restarts 2 volume error {runs[1]['volume_error']}")
    run("clump", "--restarts", "-1", CUBE, expect=1)


def test_clump_surface():
    surface = os.path.join(WORK, "clump_surface.obj")
    # (Favier needs vertices in every segment: the 8-vertex cube has none in its middle segments.)
    doc, _ = clump_json("--method", "edt", "--spheres", "5", "--no-quality", "--surface", surface, CUBE)
    check("volume_error" not in doc["clump"], "--no-quality drops the quality keys")
    V, F = read_obj(surface)
    check(len(F) > 0 and all(len(f) == 3 for f in F), "triangles")
    # Closed: every undirected edge in exactly two faces, every directed edge once (consistently oriented).
    directed = {}
    for f in F:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            directed[(a, b)] = directed.get((a, b), 0) + 1
    check(all(n == 1 for n in directed.values()), "a directed edge repeats: not consistently oriented")
    check(all((b, a) in directed for a, b in directed), "an edge has one face: the surface is not closed")
    # Outward: positive signed volume, close to the union's exact volume.
    vol = 0.0
    for a, b, c in F:
        pa, pb, pc = V[a], V[b], V[c]
        vol += (pa[0] * (pb[1] * pc[2] - pb[2] * pc[1]) - pa[1] * (pb[0] * pc[2] - pb[2] * pc[0])
                + pa[2] * (pb[0] * pc[1] - pb[1] * pc[0])) / 6
    check(vol > 0, f"surface volume {vol} should be positive (outward)")
    close(vol, doc["clump"]["volume"], 0.03 * doc["clump"]["volume"], "surface volume vs exact union volume")
    doc2, _ = info_json(surface)
    q = doc2["particles"][0]
    check(q["closed"] is True and q["manifold"] is True and q["outward"] is True, "info: closed, manifold, outward")


def test_clump_errors():
    missing = os.path.join(WORK, "no_such_particle.obj")
    p = run("clump", missing, expect=2)
    one_error_line(p, missing)
    check(p.stdout == "", f"no JSON for a missing file: {p.stdout!r}")
    p = run("clump", "--method", "bogus", CUBE, expect=1)
    check("bogus" in p.stderr and "--method" in p.stderr, f"bad --method message: {p.stderr}")
    run("clump", "--distance", "median", "--method", "favier", CUBE, expect=1)
    run("clump", expect=1)
    run("clump", "--spheres", "abc", CUBE, expect=1)
    one_error_line(run("clump", OPEN_CUBE, expect=2), OPEN_CUBE)


# grainshape roughness (docs/roughness.md, "Command line"). The shared instrument files are optional: ctest
# passes their folder in GRAINSHAPE_SHARED_DATA_DIR and the case skips when it is absent.
SHARED = os.environ.get("GRAINSHAPE_SHARED_DATA_DIR", "")


def roughness_json(*args, expect=0):
    p = run("roughness", *args, expect=expect)
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        raise Failure(f"stdout is not JSON ({e}):\n{p.stdout}")
    check(isinstance(doc.get("surfaces"), list) and isinstance(doc.get("errors"), list), "surfaces and errors lists")
    return doc, p


def test_roughness_sinusoid():
    # z = A sin(2πx/λ) over whole periods: Sq = A/√2, Sa = 2A/π, Ssk = 0, Sku = 1.5 (no form removal, no filter).
    A, lam, n, dx = 0.25, 2.0, 200, 0.05
    path = os.path.join(WORK, "sinusoid.csv")
    with open(path, "w") as f:
        f.write(f"# dx={dx} dy={dx} units=um\n")
        for _ in range(20):
            f.write(",".join(repr(A * math.sin(2 * math.pi * j * dx / lam)) for j in range(n)) + "\n")
    doc, p = roughness_json("--form", "none", path)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    s = doc["surfaces"][0]
    check(s["kind"] == "areal" and s["rows"] == 20 and s["cols"] == n, f"sizes: {s}")
    q = s["parameters"]
    close(q["Sq"], A / math.sqrt(2), 1e-12, "Sq")
    close(q["Sa"], 2 * A / math.pi, 2e-3 * A, "Sa (sampled)")
    close(q["Ssk"], 0.0, 1e-9, "Ssk")
    close(q["Sku"], 1.5, 1e-9, "Sku")
    check(len(stderr_lines(p)) == 1 and path in p.stderr, f"one summary line: {p.stderr}")
    # The L-filter with λc = λ keeps half the amplitude away from the borders (ISO 16610-61): Sq drops.
    doc, _ = roughness_json("--form", "none", "--lc", str(lam), "--periodic", path)
    close(doc["surfaces"][0]["parameters"]["Sq"], 0.5 * A / math.sqrt(2), 1e-9, "Sq of the roughness at λc = λ")


def test_roughness_shared_file():
    texture = os.path.join(SHARED, "roughness", "Texture_512.csv") if SHARED else ""
    if not texture or not os.path.exists(texture):
        print(f"skipped: shared data {texture or '(GRAINSHAPE_SHARED_DATA_DIR unset)'} absent")
        sys.exit(SKIP)
    out_json = os.path.join(WORK, "texture.json")
    p = run("roughness", "--form", "mean", "--json", out_json, texture, expect=0)
    check(p.stdout == "", f"stdout should be empty with --json: {p.stdout!r}")
    with open(out_json) as f:
        q = json.load(f)["surfaces"][0]["parameters"]
    # SHAPE's values (docs/roughness.md "Reference values reproduced").
    close(q["Sq"], 1.0000e-3, 5e-8, "Sq")
    close(q["Sa"], 7.9532e-4, 5e-9, "Sa")
    close(q["Sku"], 3.0179, 5e-5, "Sku")
    close(q["Ssk"], -0.05232, 5e-6, "Ssk")


def test_roughness_bad_file():
    bad = os.path.join(DATA, "roughness", "truncated.x3p")
    doc, p = roughness_json(bad, expect=2)
    one_error_line(p, bad)
    check(doc["surfaces"] == [] and len(doc["errors"]) == 1 and doc["errors"][0]["source"] == bad, f"errors: {doc['errors']}")


def test_roughness_robust():
    # A scratch 5 columns wide and 3 deep across a slightly rough map: the linear L-filter's mean line is pulled
    # into it (≈ 5 · dx/(αλc) · 3 ≈ 0.64 at λc = 50 dx), so the roughness shows it shallower; the robust filter
    # (ISO 16610-71) gives the scratch weight 0 and keeps its full depth.
    path = os.path.join(WORK, "scratch.csv")
    seed = 1
    with open(path, "w") as f:
        f.write("# dx=1 dy=1 units=um\n")
        for _ in range(40):
            vals = []
            for j in range(400):
                seed = (seed * 1103515245 + 12345) % 2**31
                vals.append(0.1 * (seed / 2**31 - 0.5) - (3.0 if 200 <= j < 205 else 0.0))
            f.write(",".join(repr(v) for v in vals) + "\n")
    lin, _ = roughness_json("--form", "none", "--lc", "50", path)
    rob, _ = roughness_json("--form", "none", "--lc", "50", "--robust", path)
    check(lin["errors"] == [] and rob["errors"] == [], f"errors: {lin['errors']} {rob['errors']}")
    check("robust" not in lin["surfaces"][0], "no robust entry without --robust")
    r = rob["surfaces"][0]["robust"]
    check(r["converged"] and r["iterations"] >= 2 and r["zero_weight_points"] >= 200, f"robust entry: {r}")
    sv_lin, sv_rob = lin["surfaces"][0]["parameters"]["Sv"], rob["surfaces"][0]["parameters"]["Sv"]
    check(sv_rob > 2.85 and sv_lin < 2.6, f"scratch depth: robust {sv_rob}, linear {sv_lin}")
    run("roughness", "--robust", path, expect=1)
    # --robust-order 2 (local quadratic): the same scratch is kept at full depth; bad orders are usage errors.
    rob2, _ = roughness_json("--form", "none", "--lc", "50", "--robust", "--robust-order", "2", path)
    r2 = rob2["surfaces"][0]["robust"]
    check(r2["order"] == 2 and r2["converged"] and r2["zero_weight_points"] >= 200, f"robust order 2 entry: {r2}")
    check(rob2["surfaces"][0]["parameters"]["Sv"] > 2.85, f"scratch depth, order 2: {rob2['surfaces'][0]['parameters']['Sv']}")
    run("roughness", "--lc", "50", "--robust", "--robust-order", "3", path, expect=1)
    run("roughness", "--lc", "50", "--robust-order", "1", path, expect=1)


def test_roughness_usage_errors():
    good = os.path.join(DATA, "roughness", "small_4x3.x3p")
    run("roughness", expect=1)
    run("roughness", "--form", "bogus", good, expect=1)
    run("roughness", "--slope", "bogus", good, expect=1)
    run("roughness", "--lc", "-1", good, expect=1)
    run("roughness", "--lc", "abc", good, expect=1)
    run("roughness", "--lc", "1", "--ls", "2", good, expect=1)
    run("roughness", "--bogus", good, expect=1)


def write_icosphere(path, levels, relief=0.0, k=8):
    """Unit icosphere (outward triangles); radius 1 + relief·cos(kθ) when relief is given."""
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    V = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in V]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid, G = {}, []
        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                c = [(x + y) / 2 for x, y in zip(V[a], V[b])]
                n = math.sqrt(sum(x * x for x in c))
                V.append(tuple(x / n for x in c))
                mid[key] = len(V) - 1
            return mid[key]
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = G
    with open(path, "w") as f:
        for v in V:
            r = 1 + relief * math.cos(k * math.acos(max(-1.0, min(1.0, v[2]))))
            f.write("v %.17g %.17g %.17g\n" % tuple(r * c for c in v))
        for a, b, c in F:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")


def test_characterise_roughness():
    smooth, rough = os.path.join(WORK, "sphere.obj"), os.path.join(WORK, "rough_sphere.obj")
    write_icosphere(smooth, 4)
    write_icosphere(rough, 4, relief=0.01, k=16)
    doc, _ = characterise_json("--roughness-patch", "0.5", "--roughness-lc", "1.0", smooth, rough)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    a, b = (q["roughness"] for q in doc["particles"])
    for r in (a, b):
        check(r["patches"] >= 1 and r["lambda_c"] == 1.0 and r["patch_radius"] == 0.5, f"roughness keys: {r}")
    check(a["Sq"] < 0.2 * b["Sq"], f"a smooth sphere is smoother than a rough one: {a['Sq']} vs {b['Sq']}")
    # docs/roughness.md: h = A cos(kθ) on a unit sphere, Sq ≈ A·sqrt(<cos²> − <cos>²) ≈ A/√2 at λc ≈ 2.5λ.
    close(b["Sq"], 0.01 / math.sqrt(2), 0.2 * 0.01 / math.sqrt(2), "Sq of the relief")
    doc, _ = characterise_json(smooth)
    check("roughness" not in doc["particles"][0], "no roughness without --roughness-patch")
    run("characterise", "--roughness-patch", "-1", smooth, expect=1)


# ---------------------------------------------------------------------------------------- roundness

def write_rounded_box_obj(path, lx, ly, lz, rho, n):
    """A box lx × ly × lz gridded n × n per face, each vertex projected onto the box rounded to rho."""
    half, inner = (lx / 2, ly / 2, lz / 2), (lx / 2 - rho, ly / 2 - rho, lz / 2 - rho)
    index, V, F = {}, [], []

    def vertex(p):
        key = tuple(round(c, 9) for c in p)
        if key not in index:
            q = [max(-i, min(i, c)) for c, i in zip(p, inner)]
            d = [c - e for c, e in zip(p, q)]
            norm = math.sqrt(sum(c * c for c in d))
            index[key] = len(V)
            V.append([e + rho * c / norm for e, c in zip(q, d)])
        return index[key]

    for axis in range(3):
        u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
        for sign in (-1, 1):
            grid = [[None] * (n + 1) for _ in range(n + 1)]
            for i in range(n + 1):
                for j in range(n + 1):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = sign * half[axis]
                    p[u_axis] = -half[u_axis] + 2 * half[u_axis] * i / n
                    p[v_axis] = -half[v_axis] + 2 * half[v_axis] * j / n
                    grid[i][j] = vertex(p)
            for i in range(n):
                for j in range(n):
                    a, b, c, d = grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]
                    # (u, v, axis) is right-handed, so a, b, c is counter-clockwise seen from +axis.
                    tris = [(a, b, c), (a, c, d)] if sign > 0 else [(a, c, b), (a, d, c)]
                    F.extend(tris)
    with open(path, "w") as f:
        for p in V:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        for t in F:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
    return len(V)


def test_characterise_roundness():
    grain = os.path.join(WORK, "rounded_box.obj")
    nv = write_rounded_box_obj(grain, 2.4, 2.2, 2.0, 0.7, 24)
    ply = os.path.join(WORK, "curvature.ply")
    csv_path = os.path.join(WORK, "report.csv")
    doc, p = characterise_json("--no-self-intersections", "--curvature-out", ply, "--csv", csv_path, grain)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    q = doc["particles"][0]
    check(list(q).index("curvature") > list(q).index("form"), "curvature comes after form")
    c, r = q["curvature"], q["roundness"]
    check(c["estimator"] == "jet", f"default estimator {c['estimator']}")
    for k in ("mean_H", "mean_K", "total_K", "max_k1", "min_k2", "area", "H", "K", "k1", "k2"):
        check(k in c, f"curvature: no {k}")
    close(c["total_K"], 4 * math.pi, 0.05 * 4 * math.pi, "jet total K ≈ 4π")
    close(c["max_k1"], 1 / 0.7, 0.3, "max k1 ≈ 1/ρ (the coarsest rows overshoot)")
    for k in ("inscribed_radius", "wadell", "wentworth", "corners", "corner_list", "angularity_kong_fonseca",
              "angularity_harkness_zervos", "harkness_zervos"):
        check(k in r, f"roundness: no {k}")
    close(r["inscribed_radius"], 1.0, 1e-3, "inscribed radius = c/2")
    close(r["wadell"], 0.7, 0.03, "Wadell roundness = 2ρ/c")
    close(r["wentworth"], 0.7, 0.03, "Wentworth roundness = 2ρ/c")
    check(r["corners"] == 1 and len(r["corner_list"]) == 1, f"one corner region: {r['corners']}")
    # Only the corner spheres (H = 1/ρ) are sharper than 1/R_in = 1; the edges (H = 1/2ρ = 0.71) are not.
    rho = 0.7
    a, b, cc = 2.4 - 2 * rho, 2.2 - 2 * rho, 2.0 - 2 * rho
    area = 2 * (a * b + b * cc + cc * a) + 2 * math.pi * rho * (a + b + cc) + 4 * math.pi * rho ** 2
    close(r["angularity_kong_fonseca"], 4 * math.pi * rho ** 2 / area, 0.02, "Kong-Fonseca angularity")
    hz = r["angularity_harkness_zervos"]
    check(0 < hz < 0.3 and r["harkness_zervos"]["ellipsoid"] == "inertia", f"Harkness-Zervos {r['harkness_zervos']}")
    check("(Wadell)" in p.stderr, f"summary: {p.stderr}")
    with open(ply, "rb") as f:
        header = f.read(2000).split(b"end_header")[0].decode()
    check(f"element vertex {nv}" in header and "property double k1" in header, f"PLY header:\n{header}")
    with open(csv_path) as f:
        head, row = f.readline().strip().split(","), f.readline().strip().split(",")
    check("roundness.wadell" in head and "curvature.mean_H" in head, f"CSV columns {head}")
    close(float(row[head.index("roundness.wadell")]), r["wadell"], 1e-9, "CSV roundness.wadell")

    doc, _ = characterise_json("--no-self-intersections", "--curvature", "meyer", "--angularity-ellipsoid", "mvee",
                               grain)
    q = doc["particles"][0]
    check(q["curvature"]["estimator"] == "meyer", "meyer estimator")
    close(q["curvature"]["total_K"], 4 * math.pi, 1e-9, "Gauss-Bonnet for the angle deficit")
    check(q["roundness"]["harkness_zervos"]["ellipsoid"] == "mvee", "mvee ellipsoid")
    doc, _ = characterise_json("--no-self-intersections", "--no-roundness", CUBE)
    check("curvature" not in doc["particles"][0] and "roundness" not in doc["particles"][0], "--no-roundness")
    run("characterise", "--curvature", "bogus", CUBE, expect=1)
    run("characterise", "--curvature-out", os.path.join(WORK, "no_such_dir", "c.ply"), grain, expect=2)


# ------------------------------------------------------------------------------------------- export
# grainshape export / convert --to (docs/cli.md, docs/export.md). Numbers from analytic truth: the unit
# cube (V = 1) and clumps of disjoint spheres (V = n·4πr³/3).

def test_characterise_no_inscribed_sphere():
    # --no-inscribed-sphere saves the sphere: roundness does not compute it again. Wadell and Wentworth
    # roundness, the corners and the Kong-Fonseca angularity are measured against it and are skipped with
    # the reason; curvature and the Harkness-Zervos angularity do not need it and are still reported.
    grain = os.path.join(WORK, "rounded_box.obj")
    write_rounded_box_obj(grain, 2.4, 2.2, 2.0, 0.7, 12)
    csv_path = os.path.join(WORK, "report.csv")
    full, _ = characterise_json("--no-self-intersections", grain)
    doc, p = characterise_json("--no-self-intersections", "--no-inscribed-sphere", "--csv", csv_path, grain)
    check(doc["errors"] == [], f"errors: {doc['errors']}")
    a, q = full["particles"][0], doc["particles"][0]
    check("inscribed_sphere" not in q, "no inscribed sphere")
    r = q["roundness"]
    check("inscribed sphere" in r["skipped"] and "--no-inscribed-sphere" in r["skipped"], f"reason: {r}")
    for k in ("inscribed_radius", "wadell", "wentworth", "corners", "angularity_kong_fonseca"):
        check(k not in r, f"{k} skipped")
    check(q["curvature"] == a["curvature"], "curvature as without the flag")
    check(r["angularity_harkness_zervos"] == a["roundness"]["angularity_harkness_zervos"], "Harkness-Zervos kept")
    # With the sphere, roundness uses characterise's radius (computed once).
    check(a["roundness"]["inscribed_radius"] == a["inscribed_sphere"]["radius"], "one R_in")
    check("roundness skipped" in p.stderr, f"summary: {p.stderr}")
    with open(csv_path) as f:
        head, row = f.readline().rstrip("\n").split(","), f.readline()
    check("roundness.skipped" in head, f"CSV columns {head}")
    check("no-inscribed-sphere" in row, f"CSV row has the reason: {row}")


def write_sphere_csv(path, spheres):
    with open(path, "w") as f:
        f.write("# test clump: disjoint spheres\n")
        for x, y, z, r in spheres:
            f.write(f"{x},{y},{z},{r}\n")


def read_legacy_vtk(path):
    """(points, polygons) counts of a legacy ASCII PolyData."""
    with open(path) as f:
        lines = [line.split() for line in f]
    check(lines[0][:2] == ["#", "vtk"] and ["ASCII"] in lines and ["DATASET", "POLYDATA"] in lines, "legacy VTK header")
    points = polygons = None
    for i, words in enumerate(lines):
        if words and words[0] == "POINTS":
            points = int(words[1])
            check(all(len(lines[i + 1 + k]) == 3 for k in range(points)), "3 coordinates per point")
        if words and words[0] == "POLYGONS":
            polygons = int(words[1])
            check(int(words[2]) == 4 * polygons, "triangles only")
            check(all(lines[i + 1 + k][0] == "3" for k in range(polygons)), "triangle rows")
    return points, polygons


def test_export_vtk():
    out, report = os.path.join(WORK, "cube.vtk"), os.path.join(WORK, "cube.json")
    p = run("export", CUBE, "--to", "vtk", "--density", "2", "--units", "m", "--out", out, "--json", report,
            expect=0)
    check(len(stderr_lines(p)) == 1, f"one line per particle:\n{p.stderr}")
    check(read_legacy_vtk(out) == (8, 12), "8 points, 12 triangles")
    with open(report) as f:
        doc = json.load(f)
    q = doc["particles"][0]
    close(q["volume"], 1.0, 1e-12, "volume")
    close(q["mass"], 2.0, 1e-12, "mass")
    for k in range(3):
        close(q["principal_moments"][k], 2.0 / 6.0, 1e-12, "principal moment")
        close(q["pose"]["translation"][k], 0.5, 1e-12, "pose back to the centroid")
    check(doc["files"] == [out] and doc["errors"] == [], f"files/errors: {doc}")


def test_export_yade_clumps():
    csv, out = os.path.join(WORK, "three.csv"), os.path.join(WORK, "three.txt")
    write_sphere_csv(csv, [(0, 0, 0, 0.5), (2, 0, 0, 0.5), (0, 3, 0, 0.25)])
    run("export", csv, csv, "--to", "yade-clumps", "--density", "2650", "--units", "m", "--out", out, expect=0)
    with open(out) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    check(all(line.strip() for line in lines), "no blank lines (YADE crashes on them)")
    rows = [line.split() for line in lines if not line.startswith("#")]
    check(len(rows) == 6, f"6 spheres (two clumps of 3), got {len(rows)}")
    check(all(len(r) == 5 for r in rows), "x y z r id")
    check(sorted({int(r[4]) for r in rows}) == [0, 1], "clump ids 0 and 1")
    check(sorted(float(r[3]) for r in rows) == [0.25, 0.25, 0.5, 0.5, 0.5, 0.5], "radii")


def test_export_lammps():
    csv, out = os.path.join(WORK, "two.csv"), os.path.join(WORK, "two.mol")
    write_sphere_csv(csv, [(0, 0, 0, 0.5), (2, 0, 0, 0.5)])
    rho = 2650.0
    run("export", csv, "--to", "lammps", "--density", str(rho), "--units", "m", "--out", out, expect=0)
    with open(out) as f:
        header = [line.split() for line in f if line.strip() and not line.startswith("#")]
    masses = [float(w[0]) for w in header if len(w) == 2 and w[1] == "mass"]
    check(len(masses) == 1, "one header mass line")
    close(masses[0], rho * 2 * 4 / 3 * math.pi * 0.5 ** 3, 1e-9 * rho, "header mass = density x volume")
    check(["2", "atoms"] in header, "2 atoms")


def test_export_abaqus():
    out = os.path.join(WORK, "cube.inp")
    run("export", CUBE, "--to", "abaqus", "--density", "2650", "--units", "m", "--out", out, expect=0)
    with open(out) as f:
        lines = [line.strip() for line in f]
    section, counts = None, {"*NODE": 0, "*ELEMENT": 0}
    for line in lines:
        if line.startswith("*"):
            section = line.split(",")[0].upper()
        elif line and section in counts:
            counts[section] += 1
    check(counts["*NODE"] > 0 and counts["*ELEMENT"] > 0, f"nodes and elements: {counts}")
    check(any(line.upper().startswith("*DENSITY") for line in lines), "*DENSITY")


def test_export_usage_errors():
    for target in ("vtk", "lammps", "abaqus", "yade-polyhedra"):
        p = run("export", CUBE, "--to", target, "--units", "m", expect=1)
        check("--density" in p.stderr, f"missing --density named: {p.stderr}")
        p = run("export", CUBE, "--to", target, "--density", "1", expect=1)
        check("--units" in p.stderr, f"missing --units named: {p.stderr}")
    run("export", CUBE, "--to", "bogus", "--density", "1", "--units", "m", expect=1)
    run("export", CUBE, "--to", "vtk", "--density", "1", "--units", "km", expect=1)
    run("export", CUBE, "--to", "vtk", "--density", "-1", "--units", "m", expect=1)
    run("export", "--to", "vtk", "--density", "1", "--units", "m", expect=1)
    run("convert", CUBE, os.path.join(WORK, "x.vtk"), "--to", "vtk", "--units", "m", expect=1)


def test_export_missing_file():
    missing = os.path.join(WORK, "no_such_grain.obj")
    p = run("export", missing, "--to", "vtk", "--density", "1", "--units", "m", "--out",
            os.path.join(WORK, "m.vtk"), expect=2)
    one_error_line(p, missing)
    check(not os.path.exists(os.path.join(WORK, "m.vtk")), "nothing written")
    # One bad file does not cost the others.
    out = os.path.join(WORK, "batch.txt")
    p = run("export", missing, OPEN_CUBE, CUBE, "--to", "yade-polyhedra", "--density", "1", "--units", "m",
            "--out", out, expect=2)
    check(len(stderr_lines(p)) == 3, f"two errors + one particle line:\n{p.stderr}")
    with open(out) as f:
        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
    check(rows[0] == ["0", "8", "6"], f"the cube is written (8 vertices, 6 faces): {rows[0]}")


def test_convert_to_vtk():
    out = os.path.join(WORK, "cube.vtk")
    run("convert", CUBE, out, "--to", "vtk", "--density", "1", "--units", "m", expect=0)
    check(read_legacy_vtk(out) == (8, 12), "8 points, 12 triangles")
    # Without --to, convert is unchanged: .vtk is then a mesh format of the core writer (or an error).
    ply = os.path.join(WORK, "cube.ply")
    run("convert", CUBE, ply, expect=0)
    doc, _ = info_json(ply)
    check_unit_cube(doc["particles"][0])


def write_mhd(stem, dims, labels, spacing=(1, 1, 1), element="MET_UCHAR"):
    with open(stem + ".raw", "wb") as f:
        f.write(bytes(labels))
    with open(stem + ".mhd", "w") as f:
        f.write("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\n" % dims +
                "ElementSpacing = %g %g %g\n" % spacing +
                f"ElementType = {element}\nElementDataFile = {os.path.basename(stem)}.raw\n")
    return stem + ".mhd"


def test_info_image():
    # A 3x3x3 block of label 4 and a single voxel of label 9 in a 6x5x5 image, x fastest.
    dims = (6, 5, 5)
    labels = [0] * (6 * 5 * 5)
    for z in range(1, 4):
        for y in range(1, 4):
            for x in range(1, 4):
                labels[x + 6 * (y + 5 * z)] = 4
    labels[5 + 6 * (4 + 5 * 4)] = 9
    image = write_mhd(os.path.join(WORK, "block"), dims, labels, spacing=(0.5, 1, 2))
    # The default (smooth) surface: closed, its volume the voxels' (volume-preserving level), and flagged
    # as under-resolved (27 voxels).
    doc, _ = info_json(image, "--min-voxels", "2")
    q = doc["particles"][0]
    check(q["closed"] and q["manifold"] and q["outward"], "smooth: closed, manifold, outward")
    img = q["image"]
    check(img["surface"] == "smooth" and img["under_resolved"] is True and "under-resolved" in img["warning"],
          f"smooth image entry: {img}")
    close(img["mesh_volume"], 27 * 0.5 * 1 * 2, 1e-6, "smooth: mesh volume = voxel volume")
    # The staircase: flat faces half a voxel beyond the outer centres.
    doc, _ = info_json(image, "--min-voxels", "2", "--surface", "staircase")
    names = [q["name"] for q in doc["particles"]]
    check(names == ["label 4"], f"one particle 'label 4' (label 9 below --min-voxels), got {names}")
    q = doc["particles"][0]
    check(q["closed"] and q["manifold"] and q["outward"], "closed, manifold, outward")
    img = q["image"]
    check(img["label"] == 4 and img["voxel_count"] == 27 and img["box_min"] == [1, 1, 1] and
          img["box_max"] == [3, 3, 3] and img["touches_border"] is False, f"image entry: {img}")
    close(img["voxel_volume"], 27, 1e-12, "voxel_volume")
    close(img["mesh_volume"], q["volume"], 1e-9, "mesh_volume = volume")
    lo, hi = q["bbox"]["min"], q["bbox"]["max"]
    for a, h in enumerate((0.5, 1, 2)):
        close(hi[a] - lo[a], 3 * h, 1e-12, f"extent along axis {a}")
    check(img["surface"] == "staircase", "--surface staircase")
    run("info", image, "--surface", "cubes", expect=1)
    doc, _ = info_json(image, "--voxel-size", "1", "--surface", "staircase")
    check([q["name"] for q in doc["particles"]] == ["label 4", "label 9"], "both labels by default")
    check(doc["particles"][1]["image"]["touches_border"] is True, "label 9 is on the image's last layer")
    close(doc["particles"][0]["bbox"]["max"][2] - doc["particles"][0]["bbox"]["min"][2], 3, 1e-12, "--voxel-size 1")
    doc, _ = info_json(image, "--labels", "9,12")
    check([q["name"] for q in doc["particles"]] == ["label 9"], "--labels 9,12")
    # A header whose sizes do not match the data: exit 2, one line naming the file.
    bad = write_mhd(os.path.join(WORK, "bad"), (6, 5, 6), labels)
    doc, p = info_json(bad, expect=2)
    one_error_line(p, bad)
    shared = os.environ.get("GRAINSHAPE_SHARED_DATA_DIR", "")
    tif = os.path.join(shared, "images", "SegmentedImage.tif")
    if os.path.exists(tif):
        a, _ = info_json(tif, "--voxel-size", "0.001", "--no-self-intersections")
        b, _ = info_json(tif[:-4] + ".mhd", "--no-self-intersections")
        check([q["name"] for q in a["particles"]] == ["label 1", "label 2"], "SegmentedImage: two labels")
        for qa, qb in zip(a["particles"], b["particles"]):
            check(qa["volume"] == qb["volume"] and qa["faces"] == qb["faces"], "TIFF and MetaImage agree")


# Tetrahedral meshes, point clouds and `convert IN out_dir/` (inputs.cpp, imaging module).

def cube_tets(origin, h):
    """A cube of side h at origin as six positively oriented tetrahedra (Freudenthal split)."""
    nodes = [(origin[0] + h * (i & 1), origin[1] + h * ((i >> 1) & 1), origin[2] + h * ((i >> 2) & 1))
             for i in range(8)]
    tets = []
    for t in ((0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7), (0, 4, 6, 7)):
        a, b, c, d = (nodes[k] for k in t)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        w = [d[k] - a[k] for k in range(3)]
        det = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
               u[2] * (v[0] * w[1] - v[1] * w[0]))
        tets.append(t if det > 0 else (t[0], t[1], t[3], t[2]))
    return nodes, tets


def write_two_cube_msh(path):
    """Gmsh 2.2: a unit cube (physical 1, "small") and a cube of side 2 (physical 2, "big")."""
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$PhysicalNames", "2", '3 1 "small"', '3 2 "big"',
             "$EndPhysicalNames"]
    nodes, elements = [], []
    for phys, (origin, h) in enumerate((((0, 0, 0), 1.0), ((3, 0, 0), 2.0)), start=1):
        n, t = cube_tets(origin, h)
        base = len(nodes)
        nodes += n
        elements += [(phys, [base + k + 1 for k in tet]) for tet in t]
    lines += ["$Nodes", str(len(nodes))] + [f"{i + 1} {x} {y} {z}" for i, (x, y, z) in enumerate(nodes)]
    lines += ["$EndNodes", "$Elements", str(len(elements))]
    lines += [f"{i + 1} 4 2 {phys} {phys} " + " ".join(map(str, v)) for i, (phys, v) in enumerate(elements)]
    lines += ["$EndElements"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def write_ellipsoid_xyz(path, a, b, c, n=3000):
    golden = math.pi * (3 - math.sqrt(5))
    with open(path, "w") as f:
        for i in range(n):
            z = 1 - 2 * (i + 0.5) / n
            r = math.sqrt(1 - z * z)
            f.write(f"{a * r * math.cos(golden * i)!r} {b * r * math.sin(golden * i)!r} {c * z!r}\n")
    return path


def test_tet_mesh_inputs():
    msh = write_two_cube_msh(os.path.join(WORK, "two.msh"))
    doc, p = info_json(msh)
    names = [q["name"] for q in doc["particles"]]
    check(names == ["small", "big"], f"one particle per physical group, got {names}")
    for q, v in zip(doc["particles"], (1.0, 8.0)):
        check(q["closed"] and q["manifold"] and q["outward"], f"{q['name']}: closed, manifold, outward")
        close(q["volume"], v, 1e-12, f"{q['name']} volume")
        t = q["tet_mesh"]
        check(t["tetrahedra"] == 6 and t["inverted_repaired"] == 0, f"tet_mesh entry {t}")
        close(t["tet_volume"], v, 1e-12, "tet_volume")
        close(t["surface_volume"], t["tet_volume"], 1e-12, "surface_volume = tet_volume")
    # convert: one mesh per body into a folder, format from --format.
    out = os.path.join(WORK, "bodies")
    p = run("convert", msh, out, "--format", "obj", expect=0)
    check(sorted(os.listdir(out)) == ["two_big.obj", "two_small.obj"], f"files {sorted(os.listdir(out))}")
    check(len(stderr_lines(p)) == 2, f"one line per file:\n{p.stderr}")
    back, _ = info_json(os.path.join(out, "two_big.obj"))
    close(back["particles"][0]["volume"], 8.0, 1e-12, "written body volume")
    # characterise, clump and export read the same bodies.
    run("characterise", msh, "--no-inscribed-sphere", "--no-self-intersections", expect=0)
    p = run("clump", "--method", "edt", "--spheres", "2", "--no-quality", msh, expect=0)
    rows = json.loads(p.stdout)["particles"]  # every body is clumped: a "particles" list
    check([r["particle"] for r in rows] == ["small", "big"] and rows[0]["tet_mesh"]["tetrahedra"] == 6
          and all(r["clump"]["spheres"] == 2 and len(r["clump"]["xyzr"]) == 2 for r in rows), f"clumps of both bodies: {rows}")
    run("export", msh, "--to", "vtk", "--density", "1", "--units", "m", "--out", os.path.join(WORK, "two.vtk"),
        expect=0)
    # Bad input: an unsupported element type, exit 2, one line naming the file and the line.
    bad = os.path.join(WORK, "hex.msh")
    with open(msh) as f:
        text = f.read()
    with open(bad, "w") as f:
        f.write(text.replace("\n1 4 2 1 1 ", "\n1 5 2 1 1 ", 1))
    doc, p = info_json(bad, expect=2)
    line = one_error_line(p, bad)
    check("unsupported element type 5" in line and "line " in line, f"error line: {line}")
    p = run("convert", bad, os.path.join(WORK, "bad_out"), expect=2)
    one_error_line(p, bad)


def test_point_cloud_inputs():
    xyz = write_ellipsoid_xyz(os.path.join(WORK, "ellipsoid.xyz"), 3, 2, 1)
    doc, _ = info_json(xyz, "--no-self-intersections")
    q = doc["particles"][0]
    check(q["closed"] and q["outward"], "reconstruction closed and outward")
    exact = 4 / 3 * math.pi * 6
    close(q["volume"], exact, 0.01 * exact, "ellipsoid volume within 1%")
    pc = q["point_cloud"]
    check(pc["points"] == 3000 and pc["reconstruction"] == "advancing_front" and pc["normals"] == "estimated",
          f"point_cloud entry {pc}")
    check(pc["max_distance"] < 1e-9 and pc["rms_distance"] <= pc["max_distance"], f"distances {pc}")
    doc, _ = info_json(xyz, "--reconstruction", "hull", "--no-self-intersections")
    close(doc["particles"][0]["volume"], exact, 0.01 * exact, "hull volume within 1%")
    # convert to one file, and into a folder.
    out = os.path.join(WORK, "ellipsoid.stl")
    run("convert", xyz, out, expect=0)
    check(os.path.getsize(out) > 84, "STL written")
    run("convert", xyz, os.path.join(WORK, "clouds"), expect=0)
    check(os.listdir(os.path.join(WORK, "clouds")) == ["ellipsoid.ply"], "folder holds ellipsoid.ply")
    # Usage error: unknown method; bad input: a line with two numbers.
    run("info", xyz, "--reconstruction", "poisson", expect=1)
    bad = os.path.join(WORK, "bad.xyz")
    with open(bad, "w") as f:
        f.write("0 0 0\n1 0 0\n0 1\n")
    doc, p = info_json(bad, expect=2)
    check("line 3" in one_error_line(p, bad), "names line 3")
    shared = os.environ.get("GRAINSHAPE_SHARED_DATA_DIR", "")
    block = os.path.join(shared, "pointclouds", "Block_pointcloud.xyz")
    if os.path.exists(block):
        doc, _ = info_json(block, "--no-self-intersections")
        q = doc["particles"][0]
        check(q["closed"] and q["outward"], "Block: closed and outward")


def test_convert_image():
    dims = (6, 5, 5)
    labels = [0] * (6 * 5 * 5)
    for z in range(1, 4):
        for y in range(1, 4):
            for x in range(1, 4):
                labels[x + 6 * (y + 5 * z)] = 4
    labels[5 + 6 * (4 + 5 * 4)] = 9
    image = write_mhd(os.path.join(WORK, "block"), dims, labels)
    out = os.path.join(WORK, "labels")
    run("convert", image, out, expect=0)
    check(sorted(os.listdir(out)) == ["block_label_4.ply", "block_label_9.ply"], f"files {sorted(os.listdir(out))}")
    run("convert", image, os.path.join(WORK, "only4"), "--labels", "4", "--format", "stl", expect=0)
    check(os.listdir(os.path.join(WORK, "only4")) == ["block_label_4.stl"], "--labels 4")
    # Two labels cannot go into one mesh file.
    p = run("convert", image, os.path.join(WORK, "both.ply"), expect=2)
    one_error_line(p, image)
    doc, _ = clump_json("--method", "favier", "--spheres", "2", "--no-quality", "--image-voxel-size", "2", "--labels", "4",
                        image)
    check(doc["particle"] == "label 4" and doc["image"]["voxel_size"] == [2, 2, 2], f"clump of label 4: {doc}")
    p = run("clump", "--method", "favier", "--spheres", "2", "--no-quality", "--image-voxel-size", "2", image, expect=0)
    check([r["particle"] for r in json.loads(p.stdout)["particles"]] == ["label 4", "label 9"], "every label clumped")


def main(cases=None):
    """Run the case named by argv[4] from `cases` (a module's globals; default: this file's)."""
    case = sys.argv[4]
    fn = (cases if cases is not None else globals()).get("test_" + case)
    if fn is None:
        print(f"unknown case {case}")
        return 1
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    try:
        fn()
    except Failure as e:
        print(f"FAILED {case}: {e}")
        return 1
    print(f"passed {case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
