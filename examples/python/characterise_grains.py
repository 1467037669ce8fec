"""Characterise the bundled grains in four threads and print one line each (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/characterise_grains.py [FILES...]
"""

import pathlib
import sys
from concurrent.futures import ThreadPoolExecutor

import grainshape as gs

here = pathlib.Path(__file__).resolve().parent
files = sys.argv[1:] or sorted(str(p) for p in (here.parent / "grains").glob("*.ply"))
particles = [p for f in files for p in gs.read(f)]

# analyse releases the GIL, so the threads run in parallel; results equal a serial loop's.
with ThreadPoolExecutor(max_workers=4) as pool:
    results = list(pool.map(lambda p: gs.analyse(p, dims=["min_volume", "lsq"]), particles))

for a in results:
    if not a.ok:
        print(f"{a.label}: {a.error}")
        continue
    f = a.form.form("min_volume").value
    r = a.roundness.roundness.value
    print(f"{a.name}: volume {a.mass.volume:.4g}, Wadell sphericity {a.form.sphericity_wadell:.3f}, "
          f"S/I/L {f.dimensions.S:.3g}/{f.dimensions.I:.3g}/{f.dimensions.L:.3g}, "
          f"{f.angelidakis.shape_class.name}, Wadell roundness {r.wadell:.3f}")
