"""grainshape.distributed: sample runs on a Dask cluster (docs/distributed.md).

    from distributed import Client
    import grainshape.distributed as gd
    client = Client("tcp://scheduler:8786")            # or Client(LocalCluster(n_workers=2))
    run = gd.characterise(["scan.mhd", "stones/"], client=client, jsonl="results.jsonl", dims=["min_volume"])
    run.summary()                                       # '... 3000 particles: 2998 ok, 2 failed ...'

Every function takes inputs (files, folders of files, labelled images), a Dask ``client`` (None = run here,
in this process, one particle after another) and keyword options, and streams one JSONL record per
particle to ``jsonl`` as results come back:

- ``characterise`` / ``info``: the records ``grainshape characterise --jsonl`` / ``grainshape info
  --jsonl`` write, byte for byte (they are rendered by the same C++ code), keyed by source, name and
  geometry hash; in completion order, so they equal a CLI run's lines after sorting. ``--resume`` and
  ``grainshape report`` read them; ``resume=True`` here skips what a log (of either) already holds.
- ``clump``, ``fidelity``, ``export``: one record per particle with the same key and what was made
  (sphere count and union properties, decimation levels, the files written to ``out``).

Work is cut into tasks of several particles (files batched, labelled images split into label ranges that
each worker meshes itself from the file: the image is never sent), so the scheduler's few milliseconds per
task are small against the work. A worker lost mid-run loses nothing: Dask runs its tasks again elsewhere.
A task whose worker process keeps dying (a native crash) is split down to single particles; a particle
that still kills its worker after Dask's ``distributed.scheduler.allowed-failures`` retries and
``crash_rounds`` more rounds is written as one error record, and the run goes on.
"""

import contextlib
import json
import math
import os
import pathlib
import re
import shutil
import sys
import tempfile
import threading
import time
import uuid

__all__ = ["characterise", "info", "clump", "fidelity", "export", "Run", "read_log", "expand_inputs"]

# Files a folder contributes (the readers' extensions, docs/cli.md "Inputs"); a folder holding only TIFF
# files is one image (a stack of slices), as the CLI reads it.
_FOLDER_SUFFIXES = {".stl", ".obj", ".ply", ".off", ".tif", ".tiff", ".mhd", ".mha", ".nrrd", ".nhdr",
                    ".msh", ".inp", ".vtk", ".vtu", ".xyz", ".pwn"}
_LOAD_KEYS = ("voxel_size", "min_voxels", "labels", "surface", "reconstruction", "neighbours")
# Test-only: a worker aborts (os.abort) before analysing a particle whose source contains this text, to
# stand for a native crash ("raise:TEXT": raises instead). Read in the worker process; not part of the API.
_TEST_ABORT_ENV = "GRAINSHAPE_DISTRIBUTED_TEST_ABORT"


def expand_inputs(inputs):
    """The input paths of a run, in order: a file as given, a folder of TIFF slices as one image, any
    other folder as its readable files (sorted by name, not recursive). Repeated paths count once."""
    if isinstance(inputs, (str, os.PathLike)):
        inputs = [inputs]
    out, seen = [], set()
    for item in inputs:
        p = pathlib.Path(item)
        paths = [str(item)]
        if p.is_dir():
            files = sorted(f for f in p.iterdir() if f.is_file() and not f.name.startswith("."))
            readable = [f for f in files if f.suffix.lower() in _FOLDER_SUFFIXES]
            if readable and not all(f.suffix.lower() in (".tif", ".tiff") for f in readable):
                paths = [str(f) for f in readable]
        for s in paths:
            if s not in seen:
                seen.add(s)
                out.append(s)
    return out


# ------------------------------------------------------------------------------------- the JSONL log


def _key_string(source, name, hash_):
    return f"{source}\x1f{name}\x1f{hash_}"


def read_log(path):
    """The complete particles of a JSONL log, as ``grainshape characterise --resume`` reads it (docs/cli.md,
    "Runs over many particles"): {key string: number of records} and the byte length of the complete
    part (a torn last line, or the first components of a repaired particle, follow it and are redone)."""
    done, keep, pos = {}, 0, 0
    data = pathlib.Path(path).read_bytes()
    pending_key, pending = None, []
    while pos < len(data):
        end = data.find(b"\n", pos)
        if end < 0:
            break
        line = data[pos:end + 1]
        try:
            record = json.loads(line)
        except ValueError:
            break
        pos = end + 1
        if not isinstance(record, dict) or not isinstance(record.get("key"), dict):
            break
        k = record["key"]
        ks = _key_string(k.get("source", ""), k.get("name", ""), k.get("hash", ""))
        parts = k.get("parts", 1)
        if ks != pending_key:
            pending_key, pending = ks, []
        pending.append(1)
        if len(pending) == parts:
            done[ks] = parts
            pending_key, pending = None, []
            keep = pos
    return done, keep


class _Log:
    """The JSONL file: truncated, or on resume read and cut after its last complete particle; one write
    and flush per particle (a kill leaves at most one torn line, which the next resume cuts)."""

    def __init__(self, path, resume):
        self.path = path
        self.done = {}
        if path is None:
            self.out = None
            return
        if resume and os.path.exists(path):
            self.done, keep = read_log(path)
            with open(path, "r+b") as f:
                f.truncate(keep)
            self.out = open(path, "ab")
        else:
            self.out = open(path, "wb")

    def write(self, lines):
        if self.out is not None:
            self.out.write(lines.encode("utf-8"))
            self.out.flush()

    def close(self):
        if self.out is not None:
            self.out.close()
            self.out = None


# ------------------------------------------------------------------------------- worker-side functions

_OPTIONS_CACHE = {}


def _analysis_options(analysis):
    k = json.dumps(analysis, sort_keys=True)
    o = _OPTIONS_CACHE.get(k)
    if o is None:
        from . import analysis_options

        o = _OPTIONS_CACHE[k] = analysis_options(**analysis)
    return o


def _scan_image(path, load):
    """(label, voxel_count, first z, last z) of each label a run of this image analyses (min_voxels and
    labels applied)."""
    from . import imaging

    vs = load.get("voxel_size")
    if vs is not None:
        vs = [float(vs)] * 3 if isinstance(vs, (int, float)) else [float(v) for v in vs]
    stats = imaging.label_statistics_of_file(path, vs)
    only = set(load["labels"]) if load.get("labels") else None
    return [(s.label, s.voxel_count, s.box_min[2], s.box_max[2]) for s in stats
            if s.voxel_count >= load.get("min_voxels", 1) and (only is None or s.label in only)]


def _source_message(path, error):
    """The CLI's wording of an input that cannot be read: the message, starting with the path."""
    m = str(error)
    return m if path in m else f"{path}: {m}"


def _safe(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "particle"


def _particle_file(out, source, name, hash_, suffix):
    stem = _safe(pathlib.Path(source).stem)
    if name and _safe(name) != stem:
        stem += "_" + _safe(name)
    return str(pathlib.Path(out) / f"{stem}_{hash_[:8]}{suffix}")


def _entry_record(source, name, hash_, entry):
    from . import analysis as _a

    return _a.json_record(source, name, hash_, json.dumps(entry, allow_nan=True))


def _vec(v):
    return [float(x) for x in v]


def _do_clump(p, hash_, spec):
    from . import generate_clump, mass_properties, union_properties, write_clump

    o = dict(spec["op"])
    out = o.pop("out", None)
    density = o.pop("density", 1.0)
    c = generate_clump(p.mesh, **o)
    u = union_properties(c, density)
    entry = {"source": p.source, "name": p.name,
             "clump": {"method": c.method, "parameters": c.parameters, "spheres": len(c),
                       "volume": u.volume, "surface_area": u.surface_area,
                       "sphere_volume_sum": u.sphere_volume_sum, "centroid": _vec(u.centroid),
                       "principal_moments": _vec(u.principal_moments),
                       "particle_volume": mass_properties(p.mesh).volume}}
    if out:
        f = _particle_file(out, p.source, p.name, hash_, ".csv")
        write_clump(c, f)
        entry["clump"]["file"] = f
    return entry


def _do_fidelity(p, hash_, spec):
    from . import decimate, write_mesh

    o = dict(spec["op"])
    out = o.pop("out", None)
    levels = []
    for faces in o.pop("faces"):
        r = decimate(p.mesh, faces=faces, **o)
        level = {"target_faces": int(faces), "faces": r.faces, "target_reached": r.target_reached,
                 "volume": r.volume, "volume_change": r.volume_change, "area": r.area,
                 "hausdorff": r.hausdorff, "hausdorff_to_input": r.hausdorff_to_input,
                 "hausdorff_from_input": r.hausdorff_from_input}
        if out:
            f = _particle_file(out, p.source, p.name, hash_, f"_{int(faces)}.ply")
            write_mesh(f, r.mesh)
            level["file"] = f
        levels.append(level)
    return {"source": p.source, "name": p.name, "faces_before": p.mesh.num_faces, "levels": levels}


def _do_export(p, hash_, spec):
    from . import export as _export
    from . import write_export

    from . import generate_clump

    o = dict(spec["op"])
    target, out, clump_options = o.pop("target"), o.pop("out"), o.pop("clump", None)
    t = _export.export_target(target)
    f = _particle_file(out, p.source, p.name, hash_, t.suffix)
    clumps = []
    if t.takes_clumps and (clump_options is not None or not t.takes_meshes):
        clumps = [generate_clump(p.mesh, **(clump_options or {}))]
    particles = [p] if t.takes_meshes and not clumps else []
    r = write_export(target, f, particles, clumps, name=_safe(p.name or pathlib.Path(p.source).stem), **o)
    e = r.particles[0]
    return {"source": p.source, "name": p.name,
            "export": {"target": target, "files": list(r.files), "volume": e.volume, "mass": e.mass,
                       "centroid": _vec(e.centroid), "principal_moments": _vec(e.principal_moments),
                       "warnings": list(r.warnings)}}


_OPERATIONS = {"clump": _do_clump, "fidelity": _do_fidelity, "export": _do_export}


def _load(path, labels, load):
    from . import load as _load_input

    kw = {k: v for k, v in load.items() if k != "labels"}
    if labels is not None:
        kw["labels"] = labels
    elif load.get("labels"):
        kw["labels"] = load["labels"]
    return _load_input(path, **kw)


class _Markers:
    """Which particle a dead worker process was analysing. Before each particle a worker writes its key to
    <tmp>/grainshape-dask/<run>/<pid>-<thread>.running (the written bytes outlive the process); at the start of
    each task a worker claims the files of dead processes of its host (atomic rename) and reports their
    keys. So a particle that kills its worker is told from the tasks that merely shared the worker."""

    def __init__(self, run_id):
        self.dir = os.path.join(tempfile.gettempdir(), "grainshape-dask", run_id)
        os.makedirs(self.dir, exist_ok=True)
        self.path = os.path.join(self.dir, f"{os.getpid()}-{threading.get_ident()}.running")

    def claim_dead(self):
        found = []
        for name in os.listdir(self.dir):
            if not name.endswith(".running"):
                continue
            try:
                os.kill(int(name.split("-")[0]), 0)
                continue  # alive
            except ProcessLookupError:
                pass
            except (ValueError, PermissionError):
                continue
            claimed = os.path.join(self.dir, f"{name}.claimed{os.getpid()}-{threading.get_ident()}")
            try:
                os.rename(os.path.join(self.dir, name), claimed)
                with open(claimed) as f:
                    text = f.read()
                os.remove(claimed)
                if text:
                    found.append(json.loads(text))
            except (OSError, ValueError):
                continue
        return found

    def running(self, key):
        with open(self.path, "w") as f:
            f.write(json.dumps(key))

    def done(self):
        with contextlib.suppress(OSError):
            os.remove(self.path)


def _remove_markers(run_id):
    """After a run, on every worker: the run's marker folder (what is left in it is of dead processes)."""
    shutil.rmtree(os.path.join(tempfile.gettempdir(), "grainshape-dask", run_id), ignore_errors=True)


def _run_unit(spec, parts, done, keys_only=False):
    """Worker side of one task: every particle of `parts` ((path, labels or None, index or None) each)
    that `done` (key strings) does not hold. Returns {"results": one (source, name, hash, lines, status)
    per particle in input order, status "ok", "failed", "done" (skipped, lines None) or "source_error";
    "crashed": the keys dead workers of this host were analysing (_Markers)}."""
    from . import analysis as _a

    t0, c0 = time.perf_counter(), time.thread_time()
    abort_on = os.environ.get(_TEST_ABORT_ENV)
    markers = _Markers(spec["run_id"]) if spec.get("run_id") else None
    crashed = markers.claim_dead() if markers else []
    out = []
    try:
        for path, labels, index in parts:
            if _key_string(path, "", "") in done:
                out.append((path, "", "", None, "done"))
                continue
            try:
                loaded = _load(path, labels, spec["load"])
            except Exception as e:  # the input's own problem: one record, as the CLI writes it
                out.append((path, "", "", _a.source_error_record(path, _source_message(path, e)), "source_error"))
                continue
            items = list(zip(loaded.particles, loaded.info))
            if index is not None:
                items = items[index:index + 1]
            for p, info in items:
                h = _a.geometry_hash(p.mesh)
                if keys_only or _key_string(p.source, p.name, h) in done:
                    out.append((p.source, p.name, h, None, "done"))
                    continue
                if markers:
                    markers.running([p.source, p.name, h])
                if abort_on and abort_on.removeprefix("raise:") in p.source:
                    if abort_on.startswith("raise:"):
                        raise RuntimeError("test-only failure")
                    os.abort()
                if spec["op_name"] in ("characterise", "info"):
                    _, lines, failed = _a.particle_records(p, _analysis_options(spec["analysis"]), info, spec["repair"])
                else:
                    try:
                        entry, failed = _OPERATIONS[spec["op_name"]](p, h, spec), False
                    except Exception as e:  # one particle's failure is its error record
                        entry, failed = {"source": p.source, "name": p.name, "error": _source_message(p.source, e)}, True
                    lines = _entry_record(p.source, p.name, h, entry)
                out.append((p.source, p.name, h, lines, "failed" if failed else "ok"))
    finally:
        if markers:
            markers.done()
    return {"results": out, "crashed": crashed, "seconds": time.perf_counter() - t0, "cpu": time.thread_time() - c0}


# ------------------------------------------------------------------------------------ the client side


class Run:
    """What a run did: counts (particles, ok, failed, crashed: killed their worker, resumed, unreadable
    inputs, tasks, retried), elapsed seconds, task_seconds / task_cpu (wall and CPU time summed over the
    tasks that returned), and the records of this run and the resumed ones in input order (``lines()``,
    ``records()``)."""

    def __init__(self, jsonl):
        self.jsonl = jsonl
        self.particles = self.ok = self.failed = self.crashed = self.resumed = self.unreadable = 0
        self.tasks = self.retried = 0
        self.elapsed = 0.0
        self.task_seconds = self.task_cpu = 0.0  # summed over the tasks that returned: wall and CPU time in them
        self._pos = {}  # key string -> position in input order
        self._lines = {}  # key string -> lines, without a log only (with one, the log holds them)

    def _add(self, pos, key, lines=None):
        self._pos[key] = pos
        if self.jsonl is None and lines is not None:
            self._lines[key] = lines

    def lines(self):
        """The JSONL text of the run in input order (what the CLI would have written, run serially): from
        the log when there is one (read whole: for very large runs, read the log yourself)."""
        lines = self._lines
        if self.jsonl is not None:
            lines = {}
            with open(self.jsonl, encoding="utf-8") as f:
                for line in f:
                    k = json.loads(line)["key"]
                    ks = _key_string(k["source"], k["name"], k["hash"])
                    lines[ks] = lines.get(ks, "") + line
        last = (float("inf"),)
        return "".join(lines[k] for k in sorted(lines, key=lambda k: self._pos.get(k, last)))

    def records(self):
        """Every record of the run as dicts, in input order (inputs, then particles within each)."""
        return [json.loads(line) for line in self.lines().splitlines()]

    def summary(self):
        s = (f"{self.particles} particles in {self.elapsed:.1f} s ({self.tasks} task{'' if self.tasks == 1 else 's'}): "
             f"{self.ok} ok, {self.failed} failed")
        if self.crashed:
            s += f" ({self.crashed} of them killed their worker process)"
        if self.resumed:
            s += f"; {self.resumed} resumed from {self.jsonl}"
        if self.unreadable:
            s += f"; {self.unreadable} inputs could not be read"
        return s

    def __repr__(self):
        return f"<grainshape.distributed.Run {self.summary()}>"


class _Progress:
    """done/total, rate, elapsed and ETA on one line of stderr (a terminal), as the CLI's bar."""

    def __init__(self, enabled):
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.monotonic()
        self.last = 0.0
        self.total = self.done = 0

    def tick(self, n=0, force=False):
        self.done += n
        now = time.monotonic()
        if not self.enabled or (not force and now - self.last < 0.2):
            return
        self.last = now
        t = now - self.start
        rate = self.done / t if t > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 and self.total > self.done else 0.0
        width = 24
        filled = min(width, int(width * self.done / self.total)) if self.total else 0
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total}  {rate:.1f}/s  "
                         f"{_clock(t)} ETA {_clock(eta)}\x1b[K")
        sys.stderr.flush()

    def clear(self):
        if self.enabled:
            sys.stderr.write("\r\x1b[K")
            sys.stderr.flush()


def _clock(s):
    s = int(s + 0.5)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60:02d}:{s % 60:02d}"


def _failure_text(error, doing):
    """Why a task gave up: its worker process died every time (Dask's KilledWorker), or what it raised."""
    from distributed.scheduler import KilledWorker

    if isinstance(error, KilledWorker):
        return f"the worker process {doing} died every time it ran (a crash in native code?); not retried further"
    return f"{doing} failed in the worker: {type(error).__name__}: {error}"


def _threads(client):
    if client is None:
        return 1
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:
        return 1


def _batches(items, size):
    return [items[i:i + size] for i in range(0, len(items), size)]


def _done_subset(done, parts):
    """The done keys a task needs: those of its sources (and, for label ranges, its labels)."""
    out = set()
    for path, labels, _ in parts:
        sk = _key_string(path, "", "")
        if sk in done:
            out.add(sk)
        prefix = path + "\x1f"
        names = None if labels is None else {f"label {n}" for n in labels}
        for k in done.get_by_source(path):
            if names is None or k[len(prefix):].split("\x1f", 1)[0] in names:
                out.add(k)
    return out


class _DoneIndex(dict):
    """{key string: number of records} of a log, with the keys grouped by source."""

    def __init__(self, done):
        super().__init__(done)
        self.by_source = {}
        for k in done:
            self.by_source.setdefault(k.split("\x1f", 1)[0], []).append(k)

    def get_by_source(self, source):
        return self.by_source.get(source, ())


def _run(op_name, inputs, client, *, jsonl, resume, progress, batch, crash_rounds, repair, load, analysis, op,
         echo_errors=True):
    from . import InvalidInputError

    if resume and jsonl is None:
        raise InvalidInputError("resume=True needs jsonl= (the log of the run to resume)")
    paths = expand_inputs(inputs)
    spec = {"op_name": op_name, "load": load, "analysis": analysis, "repair": bool(repair), "op": op,
            "run_id": uuid.uuid4().hex if client is not None else None}
    if op.get("out"):
        os.makedirs(op["out"], exist_ok=True)
    log = _Log(jsonl, resume)
    done = _DoneIndex(log.done)
    run = Run(jsonl)
    bar = _Progress(progress)
    t0 = time.monotonic()
    try:
        _Scheduler(client, spec, paths, done, log, run, bar, batch, crash_rounds, echo_errors).run()
        if client is not None:
            with contextlib.suppress(Exception):
                client.run(_remove_markers, spec["run_id"])
    finally:
        log.close()
        bar.clear()
        run.elapsed = time.monotonic() - t0
    return run


class _Scheduler:
    """Submits the tasks, splits and retries the ones whose workers died, writes what comes back."""

    def __init__(self, client, spec, paths, done, log, run, bar, batch, crash_rounds, echo_errors):
        self.echo_errors = echo_errors
        self.client, self.spec, self.paths, self.done = client, spec, paths, done
        self.log, self.run_, self.bar = log, run, bar
        self.threads = _threads(client)
        self.batch = batch
        self.crash_rounds = int(crash_rounds)
        self.written = set()
        self.crashes = {}  # key string -> times a dead worker was found analysing it
        self.errors = {}  # unit order -> why its task raised (not a dead worker)

    # A unit: (order, parts, round, keys_only); order is a tuple that sorts units in input order.
    def run(self):
        from . import imaging

        units, scans = [], []
        files = []
        for i, path in enumerate(self.paths):
            try:
                kind = imaging.input_kind(path).name
            except Exception:
                kind = "mesh"  # unreadable: the task reports it as the CLI does
            if kind == "image" and _key_string(path, "", "") not in self.done:
                scans.append((i, path))
            else:
                files.append((i, path))
        # Surface files: one particle each, as a rule; batched so that each worker thread gets about
        # four tasks (load balance) and no task holds more than `batch` files.
        per = self._size(len(files))
        for b in _batches(files, per):
            units.append(((b[0][0], 0), [(p, None, None) for _, p in b], 0, False))
        self.bar.total = len(files)
        if self.client is None:
            for i, path in scans:
                self._add_image(units, i, path, self._scan_local(i, path))
            for u in units:
                self._deliver(u, _run_unit(self.spec, u[1], _done_subset(self.done, u[1]), u[3]))  # no probes here
            return
        pending = {}
        from distributed import as_completed

        ac = as_completed()
        for i, path in scans:
            f = self.client.submit(_scan_image, path, self.spec["load"], pure=False, key=f"grainshape-scan-{i}")
            pending[f.key] = ("scan", i, path)
            ac.add(f)
        for u in units:
            self._submit(ac, pending, u)
        for f in ac:
            what = pending.pop(f.key)
            if what[0] == "scan":
                _, i, path = what
                new = []
                if f.status == "error":
                    self._source_error(i, path, _failure_text(f.exception(), "reading it"))
                else:
                    self._add_image(new, i, path, f.result())
                for u in new:
                    self._submit(ac, pending, u)
                f.release()
                continue
            u = what[1]
            if f.status == "error":
                for nu in self._after_failure(u, f.exception()):
                    self._submit(ac, pending, nu)
            else:
                for nu in self._deliver(u, f.result()):
                    self._submit(ac, pending, nu)
            f.release()
            self.bar.tick()

    def _size(self, n):
        if self.batch:
            return max(1, int(self.batch))
        return max(1, min(64, math.ceil(n / (4 * self.threads))))

    def _scan_local(self, i, path):
        try:
            return _scan_image(path, self.spec["load"])
        except Exception as e:
            self._source_error(i, path, e)
            return None

    def _add_image(self, units, i, path, labels):
        if labels is None:
            return
        if not labels:
            self._source_error(i, path, "no labels to mesh (all background, filtered or below --min-voxels)")
            return
        self.bar.total += len(labels)
        # Label ranges: about four tasks per worker thread, sized by voxel count (the meshing and most of
        # the analysis grow with it), at most `batch` labels each, taken in order of their first slice so
        # that a task's labels lie in few slices (the loader reads only the slices its labels span).
        per = self._size(len(labels))
        total = sum(v for _, v, _, _ in labels)
        target = total / max(1, math.ceil(len(labels) / per))
        cur, acc, k = [], 0, 0
        for label, voxels, _, _ in sorted(labels, key=lambda t: (t[2], t[0])):
            cur.append(label)
            acc += voxels
            if acc >= target or len(cur) >= per:
                units.append(((i, k), [(path, sorted(cur), None)], 0, False))
                cur, acc, k = [], 0, k + 1
        if cur:
            units.append(((i, k), [(path, sorted(cur), None)], 0, False))

    def _submit(self, ac, pending, u):
        order, parts, rnd, keys_only = u
        key = "grainshape-" + "-".join(map(str, order)) + f"-r{rnd}" + ("-keys" if keys_only else "")
        f = self.client.submit(_run_unit, self.spec, parts, _done_subset(self.done, parts), keys_only,
                               pure=False, key=key)
        pending[f.key] = ("unit", u)
        self.run_.tasks += 1
        ac.add(f)

    def _after_failure(self, u, error):
        """A task failed — its worker died too often (KilledWorker) or it raised: split it down to one input
        part, then probe that part for its particles' keys (_deliver decides which to report)."""
        from distributed.scheduler import KilledWorker

        order, parts, rnd, keys_only = u
        if not isinstance(error, KilledWorker):  # the task raised: narrowed down as a crash, then reported
            self.errors[order] = _failure_text(error, "analysing it")
        if keys_only:  # reading the input itself fails or kills the worker
            for path, labels, index in parts:
                what = f" [label {labels[0]}]" if labels else f" [particle {index + 1}]" if index is not None else ""
                self._source_error(order[0], path, _failure_text(error, f"reading it{what}"))
            return []
        if len(parts) > 1:
            return [(order + (j,), [p], rnd, False) for j, p in enumerate(parts)]
        path, labels, index = parts[0]
        if labels is not None and len(labels) > 1:
            return [(order + (j,), [(path, [lab], None)], rnd, False) for j, lab in enumerate(labels)]
        # One input part: read it without analysing (which also collects the reports of dead workers),
        # then report the particles that were seen killing a worker and retry the others.
        return [(order, parts, rnd, True)]

    def _source_error(self, i, path, error):
        from . import analysis as _a

        lines = _a.source_error_record(path, _source_message(path, error))
        self._write((i, -1), path, "", "", lines)
        self.run_.unreadable += 1

    def _deliver(self, u, returned):
        """Writes a task's records; returns the tasks it leads to (after a probe: the particles to retry)."""
        order, parts, rnd, keys_only = u
        self.run_.task_seconds += returned.get("seconds", 0.0)
        self.run_.task_cpu += returned.get("cpu", 0.0)
        for key in returned["crashed"]:
            ks = _key_string(*key)
            self.crashes[ks] = self.crashes.get(ks, 0) + 1
        results = returned["results"]
        if keys_only:
            retry, keep = [], []
            path, labels, index = parts[0]
            fresh = [j for j, r in enumerate(results) if r[4] == "done" and _key_string(*r[:3]) not in self.done]
            for j in fresh:
                ks = _key_string(*results[j][:3])
                if (self.crashes.get(ks, 0) > 0 or order in self.errors or
                        (len(fresh) == 1 and rnd >= self.crash_rounds)):
                    keep.append(j)  # seen killing its worker, or out of rounds: its error record
                elif len(fresh) == 1:
                    retry.append((order, parts, rnd + 1, False))
                else:
                    retry.append((order + (j,), [(path, None, j)], rnd + 1, False))
            results = [r if j in keep or r[4] != "done" or _key_string(*r[:3]) in self.done else None
                       for j, r in enumerate(results)]
            self.run_.retried += len(retry)
            self._deliver_results(u, results)
            return retry
        self._deliver_results(u, results)
        return []

    def _deliver_results(self, u, results):
        from . import analysis as _a

        order, parts, rnd, keys_only = u
        for j, r in enumerate(results):
            if r is None:  # retried
                continue
            source, name, h, lines, status = r
            # In input order: a labelled image's particles by label (its tasks hold label ranges by slice).
            label = name[6:] if parts[0][1] is not None and name.startswith("label ") else ""
            pos = (order[0], -2, int(label)) if label.isdigit() else order + (j,)
            ks = _key_string(source, name, h)
            if status == "done" and keys_only and ks not in self.done:
                message = self.errors.get(order, "the worker process analysing it died every time it ran (a crash "
                                                 "in native code?); not retried further")
                if self.spec["op_name"] in ("characterise", "info"):
                    lines = _a.error_record(source, name, h, message, _analysis_options(self.spec["analysis"]))
                else:
                    lines = _entry_record(source, name, h, {"source": source, "name": name,
                                                            "error": _source_message(source, message)})
                self.run_.crashed += 1
                status = "failed"
            if status == "done":
                if ks in self.done:
                    self.run_._add(pos, ks)
                    if name or h:
                        self.run_.resumed += 1
                        self.run_.particles += 1
                    else:
                        self.run_.unreadable += 1
                self.bar.tick(1)
                continue
            if status == "source_error":
                self._write(pos, source, "", "", lines)
                self.run_.unreadable += 1
                continue
            self._write(pos, source, name, h, lines)
            self.run_.particles += 1
            self.run_.ok += status == "ok"
            self.run_.failed += status == "failed"
            self.bar.tick(1)
        return []

    def _write(self, pos, source, name, h, lines):
        ks = _key_string(source, name, h)
        if ks in self.written:  # the same particle from two tasks (an input given twice): written once
            return
        self.written.add(ks)
        self.log.write(lines)
        self.run_._add(pos, ks, lines)
        if self.echo_errors:  # as the CLI: "grainshape: <message>" on stderr, whatever the progress bar
            for line in lines.splitlines():
                r = json.loads(line)
                message = r.get("source_error", r.get("error"))
                if message:
                    self.bar.clear()
                    print(f"grainshape: {message}", file=sys.stderr)


# --------------------------------------------------------------------------------------- public calls


def _split_options(options, extra=()):
    load = {k: options.pop(k) for k in list(options) if k in _LOAD_KEYS}
    if "labels" in load and load["labels"] is not None:
        load["labels"] = [int(x) for x in load["labels"]]
    op = {k: options.pop(k) for k in list(options) if k in extra}
    return load, op


def characterise(inputs, client=None, *, jsonl=None, resume=False, repair=False, progress=True, batch=None,
                 crash_rounds=1, **options):
    """``grainshape characterise`` over `inputs` on the Dask `client` (None: here, serially).

    jsonl: the log to write (the CLI's --jsonl; records in completion order); resume: keep its complete
    records and do the rest (the CLI's --resume). repair: as --repair. Input options (images, point
    clouds): voxel_size, min_voxels, labels, surface, reconstruction, neighbours, as grainshape.read().
    Analysis options: those of grainshape.analysis_options() (dims, obb, ellipsoids, roundness, ...),
    the CLI's defaults. batch: particles per task (default: about four tasks per worker thread, at most
    64). crash_rounds: extra rounds, alone, for a particle whose worker died every time Dask ran it.
    Returns a Run (counts, records in input order)."""
    load, _ = _split_options(options)
    if options.pop("keep_surface", False):
        raise TypeError("characterise: keep_surface is not available in sample runs")
    _analysis_options(options)  # bad options fail here, before anything is submitted
    return _run("characterise", inputs, client, jsonl=jsonl, resume=resume, progress=progress, batch=batch,
                crash_rounds=crash_rounds, repair=repair, load=load, analysis=options, op={})


def info(inputs, client=None, *, jsonl=None, resume=False, repair=False, progress=True, batch=None, crash_rounds=1,
         self_intersections=True, density=1.0, exact=False, strict=False, **load):
    """``grainshape info`` (checks, mass properties, hull) over `inputs`; arguments as characterise()."""
    load, _ = _split_options(load)
    analysis = dict(form=False, self_intersections=self_intersections, density=density, exact=exact, strict=strict)
    _analysis_options(analysis)
    return _run("info", inputs, client, jsonl=jsonl, resume=resume, progress=progress, batch=batch,
                crash_rounds=crash_rounds, repair=repair, load=load, analysis=analysis, op={})


def clump(inputs, client=None, *, jsonl=None, resume=False, out=None, progress=True, batch=None, crash_rounds=1,
          method="optimised", spheres=None, density=1.0, **options):
    """A sphere clump of every particle (grainshape.generate_clump: method, spheres and the method's
    options), its CSV in folder `out` (when given) and a record per particle: method, parameters, sphere
    count, the union's exact volume, area, centroid and principal moments, the particle's volume."""
    load, _ = _split_options(options)
    op = dict(options, method=method, spheres=spheres, density=density, out=out)
    return _run("clump", inputs, client, jsonl=jsonl, resume=resume, progress=progress, batch=batch,
                crash_rounds=crash_rounds, repair=False, load=load, analysis={}, op=op)


def fidelity(inputs, client=None, *, faces, jsonl=None, resume=False, out=None, progress=True, batch=None,
             crash_rounds=1, **options):
    """Every particle decimated to each face count of `faces` (grainshape.decimate; its options: policy,
    convex, isochoric, hausdorff, max_error), a record per particle with each level's faces, volume
    change and Hausdorff distances, and the meshes in `out` (PLY) when given."""
    load, _ = _split_options(options)
    faces = [int(f) for f in ([faces] if isinstance(faces, int) else faces)]
    op = dict(options, faces=faces, out=out)
    return _run("fidelity", inputs, client, jsonl=jsonl, resume=resume, progress=progress, batch=batch,
                crash_rounds=crash_rounds, repair=False, load=load, analysis={}, op=op)


def export(inputs, client=None, *, target, out, input_unit, density, jsonl=None, resume=False, progress=True,
           batch=None, crash_rounds=1, **options):
    """Every particle written for an export target (grainshape.write_export: target, input_unit, density,
    output_unit, original_pose, target_options) as its own file in folder `out`, with a record per
    particle (files, volume, mass, centroid, principal moments). Targets of clumps get the particle's
    clump, made with the keywords of ``clump=dict(method=..., spheres=...)`` (generate_clump's defaults
    when absent)."""
    load, _ = _split_options(options)
    op = dict(options, target=target, out=str(out), input_unit=input_unit, density=density)
    return _run("export", inputs, client, jsonl=jsonl, resume=resume, progress=progress, batch=batch,
                crash_rounds=crash_rounds, repair=False, load=load, analysis={}, op=op)
