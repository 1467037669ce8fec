"""grainshape.yade inside YADE (ctest label engines; docs/python.md, "YADE"): a clump, a Polyhedra body and
a PotentialParticle body made from grainshape objects without files, 100 steps of gravity on a floor
each. Checks the bodies' masses and inertia against the exact values computed here, that gravity moved
them, that they stayed where they fell and that nothing went through the floor.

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
                          Body, Ig2_Box_Sphere_ScGeom, Ig2_PP_PP_ScGeom, Ig2_Sphere_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_FrictMat_FrictMat_FrictPhys,
                          Ip2_FrictMat_FrictMat_KnKsPhys, Law2_SCG_KnKsPhys_KnKsLaw, PotentialParticle, PotentialParticle2AABB,
                          Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys, Law2_PolyhedraGeom_PolyhedraPhys_Volumetric,
                          Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator, Omega, PolyhedraMat)

try:
    from yade.minieigenHP import Vector3
except ImportError:  # older YADE builds
    from minieigen import Vector3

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

# --- a PotentialParticle body of rock_001 (mm -> m) on a PotentialParticle slab (top face at z = 0) -----------
# Boon et al. 2013's potential, normalised as YADE's Ig2_PP_PP_ScGeom evaluates it:
# f(x) = (1-k)(sum <a_i.x - d_i>^2 / r^2 - 1) + k(|x|^2 / R^2 - 1),
# <.> the Macaulay bracket; the body is f <= 0 in its own frame. YADE keeps no vertices of the body, so its
# lowest point is found here along rays from the centroid (f is convex and negative there): 4,000 spread
# over the sphere, then three rounds of 400 in shrinking cones about the lowest so far.
def pp_rays(s, u):
    a = np.array([list(s.a), list(s.b), list(s.c)]).T
    d = np.array(list(s.d))
    lo, hi = np.zeros(len(u)), np.full(len(u), 2 * s.R)
    for _ in range(60):
        t = 0.5 * (lo + hi)
        x = u * t[:, None]
        f = (1 - s.k) * (np.sum(np.maximum(x @ a.T - d, 0) ** 2, axis=1) / s.r ** 2 - 1) + s.k * (np.sum(x * x, axis=1) / s.R ** 2 - 1)
        inside = f <= 0
        lo, hi = np.where(inside, t, lo), np.where(inside, hi, t)
    return u * lo[:, None]


def sphere_directions(n):
    i = np.arange(n) + 0.5
    polar, azimuth = np.arccos(1 - 2 * i / n), np.pi * (1 + 5 ** 0.5) * i
    return np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)], axis=1)


def pp_lowest(body, s):
    Q = body.state.ori.toRotationMatrix()
    R = np.array([[Q[i, j] for j in range(3)] for i in range(3)])
    pos = np.array([body.state.pos[i] for i in range(3)])
    u = sphere_directions(4000)
    z = (pos + pp_rays(s, u) @ R.T)[:, 2]
    best, zbest = u[np.argmin(z)], z.min()
    cone = sphere_directions(400)
    cone = cone[cone[:, 2] > 0]  # a hemisphere, squeezed into a cone about +z, then turned onto `best`
    for angle in (0.1, 0.02, 0.004):
        v = cone[:, :2] * angle
        e1 = np.cross(best, [1.0, 0, 0] if abs(best[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(best, e1)
        w = best + v[:, :1] * e1 + v[:, 1:] * e2
        w /= np.linalg.norm(w, axis=1)[:, None]
        z = (pos + pp_rays(s, w) @ R.T)[:, 2]
        if z.min() < zbest:
            best, zbest = w[np.argmin(z)], z.min()
    return zbest


O.reset()
rock = gs.read(os.path.join(examples, "grains", "rock_001.ply"))[0].mesh
hull = gs.convex_hull(gs.core.scaled(rock, scale)).mesh
ppmat = FrictMat(density=rho, frictionAngle=0.5)
O.materials.append(ppmat)
qid, shape = gy.potential_particle_body(rock, ppmat, scale=scale)  # placed where the grain is
q = O.bodies[qid]
exact = gs.mass_properties(hull, density=rho)
check("potential particle mass", rel(q.state.mass, exact.mass) < 1e-12, f"{q.state.mass:.6g} kg vs hull {exact.mass:.6g} kg")
qm = sorted(q.state.inertia[i] for i in range(3))
check("potential particle inertia", max(rel(x, y) for x, y in zip(qm, np.asarray(exact.principal_moments))) < 1e-9,
      f"{qm[0]:.6g}, {qm[1]:.6g}, {qm[2]:.6g} vs {', '.join(f'{v:.6g}' for v in np.asarray(exact.principal_moments))} kg m^2")
check("potential particle centroid", np.linalg.norm(np.array([q.state.pos[i] for i in range(3)]) - np.asarray(exact.centroid)) < 1e-12,
      f"body at the hull's centroid {np.asarray(exact.centroid)}")
# The planes d + r are the hull's faces: every hull vertex is on or inside each plane and each plane holds one.
Qo = q.state.ori.toRotationMatrix()
Ro = np.array([[Qo[i, j] for j in range(3)] for i in range(3)])
local = (np.asarray(hull.V) - np.asarray(exact.centroid)) @ Ro  # body frame
planes = np.array([list(shape.a), list(shape.b), list(shape.c)]).T
reach = local @ planes.T - (np.array(list(shape.d)) + shape.r)
size = float(np.ptp(np.asarray(hull.V), axis=0).max())
check("potential particle planes are the hull's faces", abs(reach.max(axis=0)).max() < 1e-9 * size,
      f"{len(shape.d)} planes, max |max_v n.v - (d + r)| = {abs(reach.max(axis=0)).max():.2g} m")

# Lift the body so that its surface just clears the slab, then by the drop height (as the other bodies).
R, half = shape.R, 4 * shape.R
t, rr = 0.5 * R, 0.01 * R
box = Vector3(half, half, t)
floor = Body()
floor.shape = PotentialParticle(k=0.0, r=rr, R=10 * half, a=[1, -1, 0, 0, 0, 0], b=[0, 0, 1, -1, 0, 0], c=[0, 0, 0, 0, 1, -1],
                                d=[half - rr, half - rr, half - rr, half - rr, t - rr, t - rr], isBoundary=False, AabbMinMax=True,
                                minAabb=box, maxAabb=box, minAabbRotated=box, maxAabbRotated=box, fixedNormal=False)
utils._commonBodySetup(floor, 8 * half * half * t, Vector3(1, 1, 1), material=ppmat, pos=Vector3(0, 0, -t), fixed=True)
O.bodies.append(floor)
Kn = 20 * q.state.mass * 9.81 / (1e-3 * R) / (0.1 * R * R)  # a contact area of ~0.1 R^2 (KnKs stiffness per area)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([PotentialParticle2AABB()], verletDist=0.01 * R),
    InteractionLoop([Ig2_PP_PP_ScGeom(twoDimension=False, calContactArea=True, areaStep=5)],
                    [Ip2_FrictMat_FrictMat_KnKsPhys(kn_i=Kn, ks_i=0.7 * Kn, Knormal=Kn, Kshear=0.7 * Kn, useFaceProperties=False,
                                                    viscousDamping=0.5)],
                    [Law2_SCG_KnKsPhys_KnKsLaw(label="law", neverErase=False)]),
    NewtonIntegrator(damping=0.3, exactAsphericalRot=True, gravity=(0, 0, -9.81)),
]
O.dt = 0.1 * (q.state.mass / (Kn * 0.1 * R * R)) ** 0.5
q.state.pos = q.state.pos + (0, 0, drop_height(O.dt) - pp_lowest(q, shape))
start = np.array([q.state.pos[i] for i in range(3)])
# 400 steps: falling freely the body would end 0.03 R below the slab's top, 6 times the overlap allowed.
steps = 400
contacts, low, top = 0, np.inf, -np.inf
for _ in range(steps):
    O.run(1, True)
    contacts = max(contacts, O.interactions.countReal())
    low = min(low, pp_lowest(q, shape))
    top = max(top, q.state.pos[2])
end = np.array([q.state.pos[i] for i in range(3)])
# Energy: the contacts and the damping may only take energy out of the fall, never put some in.
Qe = q.state.ori.toRotationMatrix()
w = np.array([[Qe[i, j] for j in range(3)] for i in range(3)]).T @ np.array([q.state.angVel[i] for i in range(3)])
kinetic = 0.5 * q.state.mass * q.state.vel.squaredNorm() + 0.5 * sum(q.state.inertia[i] * w[i] ** 2 for i in range(3))
fallen = q.state.mass * 9.81 * (start[2] - end[2])
check("potential particle fell", end[2] < start[2], f"centre z {start[2]:.6g} -> {end[2]:.6g} m after {O.iter} steps")
check("potential particle touched the floor", contacts > 0, f"up to {contacts} contacts")
check("potential particle above the floor", low > -0.005 * R, f"lowest surface point over the run z = {low:.3g} m (R {R:.3g} m)")
check("potential particle stayed", np.linalg.norm(end[:2] - start[:2]) < 0.1 * R and top <= start[2] and kinetic <= fallen,
      f"moved {np.linalg.norm(end[:2] - start[:2]):.3g} m sideways, never above its start, kinetic energy "
      f"{kinetic:.3g} J <= {fallen:.3g} J released by the fall")
check("potential particle mass kept", rel(q.state.mass, exact.mass) < 1e-12, f"{q.state.mass:.6g} kg")

print("FAILED: " + ", ".join(failed) if failed else "ALL PASSED")
sys.stdout.flush()
os._exit(1 if failed else 0)
