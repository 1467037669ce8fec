"""``grainshape-dask``: grainshape info / characterise over a Dask cluster, for people who do not write
Python (docs/distributed.md). The options are the CLI's (docs/cli.md) and mean the same; the JSONL log
holds the CLI's records, so ``grainshape characterise --resume`` and ``grainshape report`` read it.

    grainshape-dask characterise scan.mhd stones/ --local 2 --jsonl results.jsonl
    grainshape-dask characterise scan.mhd --scheduler tcp://10.0.0.1:8786 --jsonl /shared/r.jsonl --resume
"""

import argparse
import sys

from . import distributed as gd

EXIT_SUCCESS, EXIT_USAGE, EXIT_INPUT = 0, 1, 2


def _list(text):
    return [t for t in text.split(",") if t]


def _labels(text):
    try:
        return [int(t) for t in _list(text)]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected labels like 1,2,5, got '{text}'") from None


def _positive(text):
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not v > 0 or v == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got '{text}'")
    return v


def parser():
    p = argparse.ArgumentParser(prog="grainshape-dask", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    for name, help_ in (("info", "checks, mass properties and hull of every particle"),
                        ("characterise", "the info report plus boxes, ellipsoids, spheres, form, roundness")):
        c = sub.add_parser(name, help=help_, aliases=["characterize"] if name == "characterise" else [])
        c.add_argument("files", nargs="+", help="mesh files, folders of them, labelled images, tet meshes, point clouds")
        where = c.add_mutually_exclusive_group(required=True)
        where.add_argument("--scheduler", metavar="ADDRESS", help="the Dask scheduler, e.g. tcp://10.0.0.1:8786")
        where.add_argument("--scheduler-file", metavar="PATH", help="the scheduler's file (dask scheduler --scheduler-file)")
        where.add_argument("--local", metavar="N", type=int, help="start a LocalCluster of N worker processes here")
        c.add_argument("--threads-per-worker", type=int, default=1, help="with --local (default 1)")
        c.add_argument("--jsonl", metavar="PATH", help="the log: one record per particle as it finishes")
        c.add_argument("--resume", action="store_true", help="keep the particles the log already holds")
        c.add_argument("--batch", type=int, default=None, help="particles per task (default: ~4 tasks per worker thread)")
        c.add_argument("--quiet", "-q", action="store_true", help="no progress bar and no summary line")
        c.add_argument("--repair", action="store_true", help="repair each particle first (components become particles)")
        c.add_argument("--exact", action="store_true", help="exact arithmetic for the mass properties")
        c.add_argument("--density", type=_positive, default=1.0, help="mass per unit volume (default 1)")
        c.add_argument("--no-self-intersections", action="store_true", help="skip the self-intersection test")
        c.add_argument("--strict", action="store_true", help="as grainshape --strict")
        c.add_argument("--voxel-size", type=_positive, nargs="+", help="labelled images: 1 value or x y z")
        c.add_argument("--min-voxels", type=int, default=1, help="labelled images: skip smaller labels")
        c.add_argument("--labels", type=_labels, help="labelled images: only these labels, e.g. 1,2,5")
        c.add_argument("--surface", default="smooth", choices=["smooth", "thin_plate", "staircase"])
        c.add_argument("--reconstruction", default="advancing_front", choices=["advancing_front", "hull"])
        c.add_argument("--neighbours", type=int, default=18)
        if name == "characterise":
            c.add_argument("--dims", type=_list, default=["min_volume"], help="dimension sources (default min_volume)")
            c.add_argument("--obb", type=_list, default=[], help="extra boxes, or all")
            c.add_argument("--ellipsoid", type=_list, default=[], help="extra ellipsoids, or all")
            c.add_argument("--obb-budget", type=int, default=1_000_000)
            c.add_argument("--obb-tolerance", type=float, default=1e-9)
            c.add_argument("--no-bounding-sphere", action="store_true")
            c.add_argument("--no-inscribed-sphere", action="store_true")
            c.add_argument("--no-orientation-tensor", action="store_true")
            c.add_argument("--no-roundness", action="store_true")
            c.add_argument("--curvature", default="jet", choices=["jet", "meyer"])
            c.add_argument("--angularity-ellipsoid", default="inertia", choices=["inertia", "lsq", "mvee"])
            c.add_argument("--roughness-patch", type=_positive)
            c.add_argument("--roughness-lc", type=_positive)
    return p


def _options(a):
    if a.voxel_size is not None and len(a.voxel_size) not in (1, 3):
        raise SystemExit(f"grainshape-dask: --voxel-size takes one value or three (x y z), got {len(a.voxel_size)}")
    o = dict(jsonl=a.jsonl, resume=a.resume, repair=a.repair, progress=not a.quiet, batch=a.batch,
             voxel_size=None if a.voxel_size is None else (a.voxel_size if len(a.voxel_size) == 3 else a.voxel_size[0]),
             min_voxels=a.min_voxels, labels=a.labels, surface=a.surface, reconstruction=a.reconstruction,
             neighbours=a.neighbours, self_intersections=not a.no_self_intersections, density=a.density,
             exact=a.exact, strict=a.strict)
    if a.command == "info":
        return gd.info, o
    o.update(dims=a.dims, obb=a.obb, ellipsoids=a.ellipsoid, obb_work_budget=a.obb_budget,
             obb_tolerance=a.obb_tolerance, bounding_sphere=not a.no_bounding_sphere,
             inscribed_sphere=not a.no_inscribed_sphere, orientation_tensor=not a.no_orientation_tensor,
             roundness=not a.no_roundness, curvature=a.curvature, angularity_ellipsoid=a.angularity_ellipsoid,
             roughness_patch=a.roughness_patch, roughness_cutoff=a.roughness_lc)
    return gd.characterise, o


def main(argv=None):
    a = parser().parse_args(argv)
    if a.resume and not a.jsonl:
        print("grainshape-dask: --resume needs --jsonl PATH (the log of the run to resume)", file=sys.stderr)
        return EXIT_USAGE
    if a.local is not None and a.local < 1:
        print("grainshape-dask: --local needs at least 1 worker", file=sys.stderr)
        return EXIT_USAGE
    function, options = _options(a)
    from distributed import Client, LocalCluster

    from . import Error

    cluster = None
    try:
        if a.local is not None:
            cluster = LocalCluster(n_workers=a.local, threads_per_worker=a.threads_per_worker, processes=True,
                                   host="127.0.0.1", dashboard_address=None)
            client = Client(cluster)
        elif a.scheduler_file:
            client = Client(scheduler_file=a.scheduler_file, timeout="60s")
        else:
            client = Client(a.scheduler, timeout="60s")
        with client:
            run = function(a.files, client, **options)
    except (Error, OSError, TypeError) as e:
        print(f"grainshape-dask: {e}", file=sys.stderr)
        return EXIT_INPUT if isinstance(e, (Error, OSError)) else EXIT_USAGE
    finally:
        if cluster is not None:
            cluster.close()
    if not a.quiet:
        verb = "checked" if a.command == "info" else "characterised"
        print(f"grainshape-dask: {verb} {run.summary()}", file=sys.stderr)
    return EXIT_INPUT if run.failed or run.unreadable else EXIT_SUCCESS


if __name__ == "__main__":
    sys.exit(main())
