"""analyse in a thread pool gives what it gives serially (the GIL is released in the library calls;
docs/python.md, "Threads")."""

from concurrent.futures import ThreadPoolExecutor

import grainshape as gs
from conftest import GRAINS


def forty_particles():
    base = [p for f in GRAINS for p in gs.read(str(f))]
    out = []
    for k in range(40):
        p = base[k % len(base)]
        s = 1.0 + 0.25 * (k // len(base))  # distinct particles: scaled copies
        out.append(gs.Particle(gs.core.scaled(p.mesh, s), f"{p.name} x{s}", p.source))
    return out


def test_four_threads_equal_serial():
    particles = forty_particles()
    serial = [gs.analyse(p).to_dict() for p in particles]
    with ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(lambda p: gs.analyse(p).to_dict(), particles))
    assert len(threaded) == 40
    for s, t in zip(serial, threaded):
        assert s == t, s["name"]
    # Scaling by s multiplies volumes by s³: the copies are really different particles.
    assert serial[7]["volume"] / serial[0]["volume"] == __import__("pytest").approx(1.25 ** 3, rel=1e-12)


def test_threads_over_other_calls():
    particles = forty_particles()[:12]
    serial = [(gs.mass_properties(p.mesh).volume, gs.convex_hull(p.mesh).volume, len(gs.generate_clump(p.mesh, "favier", 5)))
              for p in particles]

    def work(p):
        return gs.mass_properties(p.mesh).volume, gs.convex_hull(p.mesh).volume, len(gs.generate_clump(p.mesh, "favier", 5))

    with ThreadPoolExecutor(max_workers=4) as pool:
        assert list(pool.map(work, particles)) == serial
