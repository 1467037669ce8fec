"""grainshape.yade inside YADE (ctest label engines; docs/python.md, "YADE"): a clump and a Polyhedra body
made from grainshape objects without files, 100 steps of gravity on a floor each. Checks the bodies'
masses and inertia against the exact values computed here, that gravity moved them and that nothing went
through the floor.

    PYTHONPATH=build/python yade -n -x tests/python/yade_gravity.py EXAMPLES_DIR
Prints PASS/FAIL lines and exits 1 on any failure.
"""

import os
import sys

import numpy as np

import grainshape as gs
import grainshape.yade as gy
from yade import utils
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Polyhedra_Aabb, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, Ig2_Wall_Polyhedra_PolyhedraGeom, ForceResetter, FrictMat,
                          Ig2_Box_Sphere_ScGeom, Ig2_Sphere_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys,
                          Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys, Law2_PolyhedraGeom_PolyhedraPhys_Volumetric,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator, Omega, PolyhedraMat)

O = Omega()
examples = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "examples")
failed = []


def check(name, ok, detail):
    print(("PASS " if ok else "FAIL ") + name + ": " + detail)
    if not ok:
        failed.append(name)


def rel(a, b):
    return abs(a - b) / abs(b)


# 100 steps at half the P-wave time step: a body dropped from the height it falls in 40 steps reaches the
# floor during the run.
def drop_height(dt):
    return 0.5 * 9.81 * (40 * dt) ** 2


# --- a clump of the bundled rock_001 (mm) as metres, on a box floor with its top at z = 0 --------------------
rock = gs.read(os.path.join(examples, "grains", "rock_001.ply"))[0].mesh
c = gs.generate_clump(rock, "optimised", spheres=6, restarts=0)
scale, rho = 1e-3, 2650.0
lift = -scale * float(np.min(c.centres[:, 2] - c.radii))
c = gs.Clump(np.asarray(c.centres) + [0.0, 0.0, lift / scale], c.radii)

mat = FrictMat(density=rho, young=1e7, poisson=0.3, frictionAngle=0.5)
O.materials.append(mat)
O.bodies.append(utils.box(center=(0, 0, -0.005), extents=(0.05, 0.05, 0.005), fixed=True, material=mat))
cid, members = gy.clump_bodies(c, mat, scale=scale)
b = O.bodies[cid]

# Independent: the exact union in metres, its tensor moved to YADE's clump centre (parallel axes).
u = gs.union_properties(gs.Clump(np.asarray(c.centres) * scale, np.asarray(c.radii) * scale), rho)
d = np.array([b.state.pos[i] for i in range(3)]) - np.asarray(u.centroid)
J = np.asarray(u.inertia) + u.mass * (d.dot(d) * np.eye(3) - np.outer(d, d))
check("clump mass", rel(b.state.mass, u.mass) < 1e-12, f"{b.state.mass:.6g} kg vs exact union {u.mass:.6g} kg")
trace = sum(b.state.inertia[i] for i in range(3))
check("clump inertia trace", rel(trace, np.trace(J)) < 1e-9, f"{trace:.6g} vs {np.trace(J):.6g} kg m^2")
check("clump not the sphere sum", u.volume < u.sphere_volume_sum, f"union {u.volume:.4g} < sum {u.sphere_volume_sum:.4g} m^3")

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.3),
]
O.dt = 0.5 * utils.PWaveTimeStep()
b.state.pos = b.state.pos + (0, 0, drop_height(O.dt))  # members follow their clump
z0 = b.state.pos[2]
contacts = 0
for _ in range(100):
    O.run(1, True)
    contacts = max(contacts, O.interactions.countReal())
lowest = min(O.bodies[i].state.pos[2] - O.bodies[i].shape.radius for i in members)
rmin = float(np.min(c.radii)) * scale
check("clump fell", b.state.pos[2] < z0, f"centre z {z0:.6g} -> {b.state.pos[2]:.6g} m after {O.iter} steps")
check("clump above the floor", lowest > -0.05 * rmin, f"lowest sphere point z = {lowest:.3g} m (radius {rmin:.3g} m)")
check("clump touched the floor", contacts > 0, f"up to {contacts} contacts")
check("clump mass kept", rel(b.state.mass, u.mass) < 1e-12, f"{b.state.mass:.6g} kg")

# --- a Polyhedra body of a 1 cm dodecahedron on a wall (the plane z = 0) ----------------------------------------
# (the bundled Dodecahedron.stl is a rounded one with 130 hull vertices, on which YADE's utils.polyhedron
# does not return: Polyhedra are meant for few vertices.)
O.reset()
dodeca = gs.core.scaled(gs.core.platonic("dodecahedron"), 0.01)
ca, sa, cb, sb = np.cos(0.3), np.sin(0.3), np.cos(0.2), np.sin(0.2)  # tilted: no face parallel to the floor
tilt = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]]) @ np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
dodeca = gs.core.transformed(dodeca, tilt, np.zeros(3))
pmat = PolyhedraMat(density=rho, young=1e8, poisson=0.3)
O.materials.append(pmat)
size = float(np.ptp(np.asarray(dodeca.V), axis=0).max())
O.bodies.append(utils.wall(0, axis=2, sense=1, material=pmat))  # the plane z = 0, facing up
lift = -float(np.min(np.asarray(dodeca.V)[:, 2]))
pid = gy.polyhedron_body(gs.core.translated(dodeca, [0.0, 0.0, lift]), pmat)
p = O.bodies[pid]
hull = gs.mass_properties(gs.convex_hull(dodeca).mesh, density=rho)
check("polyhedron mass", rel(p.state.mass, hull.mass) < 1e-9, f"{p.state.mass:.6g} vs hull {hull.mass:.6g}")
ptrace = sum(p.state.inertia[i] for i in range(3))
check("polyhedron inertia trace", rel(ptrace, np.trace(np.asarray(hull.inertia))) < 1e-6,
      f"{ptrace:.6g} vs {np.trace(np.asarray(hull.inertia)):.6g}")

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Wall_Polyhedra_PolyhedraGeom()], [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                    [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.3),
]
# PWaveTimeStep looks at spheres only: the same estimate, size·sqrt(ρ/E), with a safety factor.
O.dt = 0.2 * size * (rho / pmat.young) ** 0.5
p.state.pos = p.state.pos + (0, 0, drop_height(O.dt))
z0 = p.state.pos[2]
contacts = 0
for _ in range(100):
    O.run(1, True)
    contacts = max(contacts, O.interactions.countReal())
R = p.state.ori.toRotationMatrix()
low = min((p.state.pos + R * v)[2] for v in p.shape.v)
check("polyhedron fell", p.state.pos[2] < z0, f"centre z {z0:.6g} -> {p.state.pos[2]:.6g} after {O.iter} steps")
check("polyhedron above the floor", low > -0.02 * size, f"lowest vertex z = {low:.3g} (size {size:.3g})")
check("polyhedron touched the floor", contacts > 0, f"up to {contacts} contacts")

print("FAILED: " + ", ".join(failed) if failed else "ALL PASSED")
sys.stdout.flush()
os._exit(1 if failed else 0)
