#!/usr/bin/env python3
"""Engine tests of the export module: write a case with grainshape_export_engine_fixture, load it into the
real program (YADE, LAMMPS, LIGGGHTS, CalculiX, VTK), and compare the program's numbers with ours.

usage: run_engine.py ENGINE CASE FIXTURE_BINARY WORKDIR
Exit 0 = agreement, 1 = disagreement or engine failure, 4 = engine not installed (ctest SKIP_RETURN_CODE).
Runs headless; every engine is given a timeout. Uses only Python's standard library (vtk only for ENGINE=vtk,
run with Debian's /usr/bin/python3)."""
import os
import re
import shutil
import subprocess
import sys

SKIP = 4


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, cwd, timeout=120, env=None):
    e = dict(os.environ)
    e.pop("DISPLAY", None)
    e["OMP_NUM_THREADS"] = "1"
    if env:
        e.update(env)
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=timeout, env=e, stdin=subprocess.DEVNULL)
    return p.returncode, p.stdout


def expected(workdir):
    vals = {}
    with open(os.path.join(workdir, "expected.txt")) as f:
        for line in f:
            k, v = line.split()
            vals[k] = float(v)
    return vals


def check(name, got, want, rel):
    err = abs(got - want) / abs(want) if want != 0 else abs(got)
    status = "ok" if err <= rel else "MISMATCH"
    print("%-22s engine %.17g  ours %.17g  rel.err %.3e  (tolerance %.1e) %s" % (name, got, want, err, rel, status))
    return err <= rel


def need(binary):
    path = shutil.which(binary)
    if path is None:
        print("SKIP: %s is not installed" % binary)
        sys.exit(SKIP)
    return path


def parse_values(out, tag):
    """Lines 'TAG v1 v2 ...' printed by the engine-side script."""
    rows = [l.split()[1:] for l in out.splitlines() if l.startswith(tag + " ")]
    return [[float(x) for x in r] for r in rows]


# --- YADE -------------------------------------------------------------------------------------------------
YADE_CLUMPS = """
from yade import ymport
mat = O.materials.append(FrictMat(density=2650))  # textClumps files carry no density
ids = ymport.textClumps('clumps.txt', discretization=%(disc)d, material=mat)
for cid, members in ids:
    b = O.bodies[cid]
    print('BODY %%.17g %%.17g %%.17g %%.17g' %% (b.state.mass, b.state.inertia[0], b.state.inertia[1], b.state.inertia[2]))
"""
YADE_SCRIPT = """
exec(open('clumps.py').read())
for cid in grainshape_clump_ids:
    b = O.bodies[cid]
    print('BODY %.17g %.17g %.17g %.17g' % (b.state.mass, b.state.inertia[0], b.state.inertia[1], b.state.inertia[2]))
"""
YADE_POLY = """
from yade import ymport
m = PolyhedraMat(density=%(rho).17g)
O.materials.append(m)
ids = O.bodies.append(ymport.textPolyhedra('polyhedra.txt', material=m))
for i in ids:
    b = O.bodies[i]
    print('BODY %%.17g %%.17g %%.17g %%.17g %%.17g' %% (b.shape.GetVolume(), b.state.mass, b.state.inertia[0], b.state.inertia[1], b.state.inertia[2]))
"""


YADE_LEVELSET = """
GRAINSHAPE_NO_AUTO = True
exec(open('levelset.py').read())
mat = O.materials.append(FrictMat(density=%(rho).17g))
ids = grainshape_add_levelsets(material=mat, place=False, exact=True)
b = O.bodies[ids[0]]
s = b.shape
c = s.center()
I = s.inertia()
print('LS %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%d %%.17g %%.17g %%.17g %%.17g %%d' %% (s.volume(), c[0], c[1], c[2],
      I[0], I[1], I[2], len(s.surfNodes), b.state.mass, b.state.inertia[0], b.state.inertia[1], b.state.inertia[2], s.nSurfNodes))
"""

# Gravity deposition onto a floor inside four walls, shared by the YADE shapes: each script defines `ids`
# (the dynamic bodies), `extent(b)` (lowest z and the x/y range of the body's surface points, spheres
# included by their radius), O.engines and O.dt; this part drops the bodies from a staggered column and
# runs in chunks until they are at rest or the step/wall-time bound is reached.
YADE_DEPOSIT_HEAD = """
import time
GRAINSHAPE_NO_AUTO = True
R = %(radius).17g   # largest centroid-to-surface distance of the grains
half = 3 * R        # half width of the box (walls at x, y = +-half, floor at z = 0)
"""
YADE_DEPOSIT_RUN = """
if 'spin' not in globals():
    spin = lambda w: w.norm()
for n, i in enumerate(ids):   # a staggered column: no initial overlaps
    O.bodies[i].state.pos = O.bodies[i].state.refPos = Vector3((n - 1) * 1.2 * R, 0.3 * R * (n %% 2), (1.5 + 2.2 * n) * R)
m0 = sum(O.bodies[i].state.mass for i in ids)
t0 = time.time()
steps, chunk, vmax = 0, 1000, 1e9
v_ref = (2 * 9.81 * (2.2 * len(ids)) * R) ** 0.5   # speed after falling the stack height
while steps < %(max_steps)d and time.time() - t0 < %(max_seconds)g:
    O.run(chunk, True)
    steps += chunk
    vmax = max(max(O.bodies[i].state.vel.norm(), spin(O.bodies[i].state.angVel) * R) for i in ids)
    if steps >= 5000 and vmax < 1e-3 * v_ref:
        break
print('DROP steps %%d wall %%.1f dt %%.3g vmax %%.6g v_ref %%.6g unbalanced %%.6g' %% (steps, time.time() - t0, O.dt, vmax, v_ref, unbalancedForce()))
print('MASS %%.17g %%.17g' %% (m0, sum(O.bodies[i].state.mass for i in ids)))
for i in ids:
    b = O.bodies[i]
    zmin, xymin, xymax = extent(b)
    print('GRAIN %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g' %% (b.state.pos[2], zmin, xymin, xymax, half,
          b.state.mass, b.state.inertia[0], b.state.inertia[1], b.state.inertia[2], b.state.vel.norm(), b.state.angVel.norm()))
import sys
sys.stdout.flush()
"""
YADE_DEPOSIT_CLUMPS = """
exec(open('clumps.py').read())
mat = O.materials.append(FrictMat(density=%(rho).17g, frictionAngle=0.5))
ids = grainshape_add_clumps(material=mat, place=False, exact=True)
O.bodies.append(utils.box(center=(0, 0, -R), extents=(half, half, R), fixed=True, material=mat))
for (p, a) in (((-half, 0, 0), 0), ((half, 0, 0), 0), ((0, -half, 0), 1), ((0, half, 0), 1)):
    O.bodies.append(utils.wall(p, a, material=mat))
def extent(b):
    s = [(O.bodies[m].state.pos, O.bodies[m].shape.radius) for m in b.shape.members.keys()]
    return (min(p[2] - r for p, r in s), min(min(p[0], p[1]) - r for p, r in s), max(max(p[0], p[1]) + r for p, r in s))
m_min = min(O.bodies[i].state.mass for i in ids)
kn = 20 * sum(O.bodies[i].state.mass for i in ids) * 9.81 / (1e-3 * R)
O.engines = [ForceResetter(),
             InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                             [Ip2_FrictMat_FrictMat_FrictPhys(kn=MatchMaker(algo='val', val=kn), ks=MatchMaker(algo='val', val=0.7 * kn))],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81))]
O.dt = 0.1 * (m_min / kn) ** 0.5
"""
YADE_DEPOSIT_POLYHEDRA = """
from yade import ymport
mat = PolyhedraMat(density=%(rho).17g, young=1e8, poisson=0.25, frictionAngle=0.5)
O.materials.append(mat)
ids = O.bodies.append(ymport.textPolyhedra('polyhedra.txt', material=mat))
for (p, a) in (((0, 0, 0), 2), ((-half, 0, 0), 0), ((half, 0, 0), 0), ((0, -half, 0), 1), ((0, half, 0), 1)):
    O.bodies.append(utils.wall(p, a, material=mat))
def extent(b):
    pts = [b.state.pos + b.state.ori * v for v in b.shape.v]
    return (min(p[2] for p in pts), min(min(p[0], p[1]) for p in pts), max(max(p[0], p[1]) for p in pts))
O.engines = [ForceResetter(),
             InsertionSortCollider([Bo1_Polyhedra_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom(), Ig2_Wall_Polyhedra_PolyhedraGeom()],
                             [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                             [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
             NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81))]
O.dt = 0.2 * (min(O.bodies[i].state.mass for i in ids) / (1e8 * R)) ** 0.5
# A Polyhedra contact is one point, so nothing resists a spin about the vertical: rest is judged on the
# translation and the horizontal components of the angular velocity.
spin = lambda w: (w[0] ** 2 + w[1] ** 2) ** 0.5
"""


# Level sets: LS-DEM contacts (Ig2_Box_LevelSet_ScGeom, Ig2_Wall_LevelSet_ScGeom, Ig2_LevelSet_LevelSet_ScGeom)
# with the linear Cundall-Strack law, as YADE's examples/levelSet/discharge.py; surface nodes as the
# lowest points.
YADE_DEPOSIT_LEVELSET = """
exec(open('levelset.py').read())
mat = O.materials.append(FrictMat(density=%(rho).17g, frictionAngle=0.5))
ids = grainshape_add_levelsets(material=mat, place=False, exact=True)
O.bodies.append(utils.box(center=(0, 0, -R), extents=(half, half, R), fixed=True, material=mat))
for (p, a) in (((-half, 0, 0), 0), ((half, 0, 0), 0), ((0, -half, 0), 1), ((0, half, 0), 1)):
    O.bodies.append(utils.wall(p, a, material=mat))
def extent(b):
    pts = [b.state.pos + b.state.ori * p for p in b.shape.surfNodes]
    return (min(p[2] for p in pts), min(min(p[0], p[1]) for p in pts), max(max(p[0], p[1]) for p in pts))
kn = 20 * sum(O.bodies[i].state.mass for i in ids) * 9.81 / (1e-3 * R)
O.engines = [ForceResetter(),
             InsertionSortCollider([Bo1_LevelSet_Aabb(), Bo1_Box_Aabb(), Bo1_Wall_Aabb()], verletDist=0),
             InteractionLoop([Ig2_LevelSet_LevelSet_ScGeom(), Ig2_Box_LevelSet_ScGeom(), Ig2_Wall_LevelSet_ScGeom()],
                             [Ip2_FrictMat_FrictMat_FrictPhys(kn=MatchMaker(algo='val', val=kn), ks=MatchMaker(algo='val', val=0.7 * kn))],
                             [Law2_ScGeom_FrictPhys_CundallStrack(sphericalBodies=False)]),
             NewtonIntegrator(damping=0.3, gravity=(0, 0, -9.81))]
O.dt = 0.1 * (min(O.bodies[i].state.mass for i in ids) / kn) ** 0.5
"""


# PotentialParticle (Boon et al. 2013): KnKs contact law as in YADE's PotentialParticles examples; the floor
# is a fixed PotentialParticle slab (top face at z = 0; no side walls). PotentialParticle contacts cost
# ~3 ms per step here, so the run is a short deposition (bounded at 12,000 steps, 40 s): the grains land
# and interact with the floor; rest is not required.
YADE_DEPOSIT_PP = """
exec(open('pp.py').read())
mat = O.materials.append(FrictMat(density=%(rho).17g, frictionAngle=0.5))
ids = grainshape_add_bodies(material=mat, place=False)
f = Body()
t, rr = 0.5 * R, 0.01 * R
box = Vector3(half, half, t)
f.shape = PotentialParticle(k=0.0, r=rr, R=10 * half, a=[1, -1, 0, 0, 0, 0], b=[0, 0, 1, -1, 0, 0], c=[0, 0, 0, 0, 1, -1],
    d=[half - rr, half - rr, half - rr, half - rr, t - rr, t - rr], isBoundary=False, AabbMinMax=True,
    minAabb=box, maxAabb=box, minAabbRotated=box, maxAabbRotated=box, fixedNormal=False)
utils._commonBodySetup(f, 8 * half * half * t, Vector3(1, 1, 1), material=mat, pos=Vector3(0, 0, -t), fixed=True)
O.bodies.append(f)
def extent(b):
    # YADE keeps no vertices of a PotentialParticle: the centroid stands for the body (above the floor's
    # top and between the walls' planes), a weaker check than the surface points of the other shapes.
    p = b.state.pos
    return (p[2], min(p[0], p[1]), max(p[0], p[1]))
Kn = 20 * sum(O.bodies[i].state.mass for i in ids) * 9.81 / (1e-3 * R) / (0.1 * R * R)
O.engines = [ForceResetter(),
             InsertionSortCollider([PotentialParticle2AABB()], verletDist=0.01 * R),
             InteractionLoop([Ig2_PP_PP_ScGeom(twoDimension=False, calContactArea=True, areaStep=5)],
                             [Ip2_FrictMat_FrictMat_KnKsPhys(kn_i=Kn, ks_i=0.7 * Kn, Knormal=Kn, Kshear=0.7 * Kn, useFaceProperties=False, viscousDamping=0.5)],
                             [Law2_SCG_KnKsPhys_KnKsLaw(label='law', neverErase=False)]),
             NewtonIntegrator(damping=0.3, exactAsphericalRot=True, gravity=(0, 0, -9.81))]
O.dt = 0.1 * (min(O.bodies[i].state.mass for i in ids) / (Kn * 0.1 * R * R)) ** 0.5
"""


def yade_deposit(case, workdir, want, exe):
    """Gravity deposition of exported grains (YADE clumps or Polyhedra): at rest within the bounds,
    mass conserved, every grain above the floor and inside the walls, YADE's inertia = the export's."""
    rho = 2650.0
    body = {"deposit_clumps": YADE_DEPOSIT_CLUMPS, "deposit_polyhedra": YADE_DEPOSIT_POLYHEDRA,
            "levelset_drop": YADE_DEPOSIT_LEVELSET, "deposit_potential_particles": YADE_DEPOSIT_PP}[case]
    short = case == "deposit_potential_particles"
    script = (YADE_DEPOSIT_HEAD + body + YADE_DEPOSIT_RUN) % {"rho": rho, "radius": want["radius"],
                                                             "max_steps": 12000 if short else 300000,
                                                             "max_seconds": 40 if short else 50}
    with open(os.path.join(workdir, "load.py"), "w") as f:
        f.write(script)
    rc, out = run([exe, "-n", "-x", "load.py"], workdir, timeout=300)
    return deposit_checks(rc, out, want, case, require_rest=not short)


def deposit_checks(rc, out, want, case, require_rest=True):
    drop = [l for l in out.splitlines() if l.startswith("DROP ")]
    mass = parse_values(out, "MASS")
    grains = parse_values(out, "GRAIN")
    if rc != 0 or not drop or len(mass) != 1 or len(grains) != int(want["bodies"]):
        print(out[-4000:])
        fail("the engine exited with %d; the deposition printed no result" % rc)
    print(drop[0])
    t = drop[0].split()
    vmax, v_ref = float(t[8]), float(t[10])
    R = want["radius"]
    ok = check("total mass before", mass[0][0], want["total_mass"], 1e-12)
    ok &= check("total mass after", mass[0][1], want["total_mass"], 1e-12)
    rest = vmax < 1e-3 * v_ref
    print("at rest: max speed %.3e (also angular x R) < 1e-3 x %.3e: %s%s" % (vmax, v_ref, rest, "" if require_rest else " (not required)"))
    if require_rest:
        ok &= rest
    for k, g in enumerate(grains):
        zc, zmin, xymin, xymax, half = g[0:5]
        # Soft contacts overlap a little: allow 1 % of R below the floor (z = 0) and beyond the walls.
        above = zc > 0 and zmin > -0.01 * R
        inside = xymin > -half - 0.01 * R and xymax < half + 0.01 * R
        print("grain %d: centroid z %.4g R, lowest point %.3e R, inside |x|,|y| <= %.4g R: above %s, inside %s"
              % (k, zc / R, zmin / R, max(-xymin, xymax) / R, above, inside))
        ok &= above and inside
        ok &= check("grain %d mass" % k, g[5], want["mass%d" % k], 1e-12)
        if case == "deposit_clumps":
            # YADE keeps the diagonal of our tensor in its own clump axes: the trace is invariant.
            ok &= check("grain %d inertia trace" % k, sum(g[6:9]), want["yade_trace%d" % k], 1e-9)
        else:
            for i, m in enumerate(sorted(g[6:9])):
                ok &= check("grain %d moment %d" % (k, i + 1), m, want["moment%d_%d" % (k, i + 1)], 1e-9)
    return ok


def yade_levelset(case, workdir, want, exe):
    rho = 2650.0
    if case == "levelset_drop":
        return yade_deposit(case, workdir, want, exe)
    with open(os.path.join(workdir, "load.py"), "w") as f:
        f.write(YADE_LEVELSET % {"rho": rho} + "\nimport sys\nsys.stdout.flush()\n")
    rc, out = run([exe, "-n", "-x", "load.py"], workdir)
    rows = parse_values(out, "LS")
    if rc != 0 or len(rows) != 1:
        print(out[-4000:])
        fail("yade exited with %d and printed %d level sets" % (rc, len(rows)))
    r = rows[0]
    h, d = want["spacing"], want["d_eq"]
    q = (h / d) ** 2
    # YADE's own grid integration against our reproduction of it (yade_levelset_grid_properties).
    ok = check("grid volume (ours)", r[0], want["grid_volume"], 1e-9)
    for i in range(3):
        ok &= check("grid centroid %d (ours)" % (i + 1), r[1 + i], want["grid_centroid%d" % (i + 1)], 1e-9)
        ok &= check("grid inertia %d (ours)" % (i + 1), r[4 + i], want["grid_diagonal%d" % (i + 1)], 1e-9)
    # YADE's grid integration against the mesh (divergence theorem): tolerances shrinking with h
    # (validation/levelset_convergence.cpp, 11 grains, h <= d_eq/10: volume within 1.7 (h/d_eq)^2, moments
    # within 3.6 (h/d_eq)^2): volume 2 (h/d_eq)^2, principal moments 4 (h/d_eq)^2; the centroid sits
    # (h/2)(1,1,1) off (within 0.033 h there), as YADE puts each voxel at its centre but tests its lowest corner.
    ok &= check("volume vs mesh", r[0], want["volume"], 2 * q)
    for i, m in enumerate(r[4:7]):
        ok &= check("moment %d vs mesh" % (i + 1), m, want["moment%d" % (i + 1)], 4 * q)
    off = max(abs(r[1 + i] - h / 2) for i in range(3))
    print("centroid - (h/2)(1,1,1): %.3e h (tolerance 0.05 h); |centroid| = %.3f h (tolerance sqrt(3)/2 h + 0.05 h)"
          % (off / h, sum(r[1 + i] ** 2 for i in range(3)) ** 0.5 / h))
    ok &= off < 0.05 * h and sum(r[1 + i] ** 2 for i in range(3)) ** 0.5 < (3 ** 0.5 / 2 + 0.05) * h
    ok &= check("surface nodes", r[7], want["surface_nodes"], 0)
    ok &= check("mass (exact)", r[8], want["mass"], 1e-12)
    for i, m in enumerate(r[9:12]):
        ok &= check("state inertia %d (exact)" % (i + 1), m, want["state_moment%d" % (i + 1)], 1e-12)
    return ok


def yade(case, workdir, want):
    exe = need("yade")
    if case.startswith("levelset_"):
        return yade_levelset(case, workdir, want, exe)
    if case.startswith("deposit_"):
        return yade_deposit(case, workdir, want, exe)
    if case.startswith("clumps_"):
        disc = int(case.rsplit("_disc", 1)[1])
        script = YADE_CLUMPS % {"disc": disc}
    elif case.startswith("script_"):
        script = YADE_SCRIPT
    else:
        script = YADE_POLY % {"rho": 2650.0}
    with open(os.path.join(workdir, "load.py"), "w") as f:
        f.write(script + "\nimport sys\nsys.stdout.flush()\n")
    rc, out = run([exe, "-n", "-x", "load.py"], workdir)
    rows = parse_values(out, "BODY")
    if rc != 0 or len(rows) != 1:
        print(out)
        fail("yade exited with %d and printed %d bodies" % (rc, len(rows)))
    r = rows[0]
    ok = True
    if case.startswith("clumps_"):
        disc = int(case.rsplit("_disc", 1)[1])
        if disc == 0:
            ok &= check("mass (sphere sum)", r[0], want["sphere_sum_mass"], 1e-12)
        else:
            ok &= check("mass (grid %d)" % disc, r[0], want["union_mass"], 5e-3)
            for i, m in enumerate(sorted(r[1:4])):
                ok &= check("moment %d (grid)" % (i + 1), m, want["moment%d" % (i + 1)], 5e-3)
    elif case.startswith("script_"):
        ok &= check("mass (exact union)", r[0], want["union_mass"], 1e-12)
        # YADE keeps only the diagonal of our tensor in its own clump axes: the trace is invariant.
        ok &= check("inertia trace", sum(r[1:4]), sum(want["shifted_moment%d" % i] for i in (1, 2, 3)), 1e-9)
        if case.endswith("_A"):  # symmetric: YADE's axes are principal, the diagonal is exact
            for i, m in enumerate(sorted(r[1:4])):
                ok &= check("moment %d" % (i + 1), m, want["shifted_moment%d" % (i + 1)], 1e-9)
        else:
            for i, m in enumerate(sorted(r[1:4])):
                print("moment %d: YADE diagonal %.9g, principal %.9g (products dropped by YADE)"
                      % (i + 1, m, want["shifted_moment%d" % (i + 1)]))
    else:
        ok &= check("volume", r[0], want["volume"], 1e-9)
        ok &= check("mass", r[1], want["mass"], 1e-9)
        for i, m in enumerate(sorted(r[2:5])):
            ok &= check("moment %d" % (i + 1), m, want["moment%d" % (i + 1)], 1e-9)
    return ok


# --- LAMMPS -----------------------------------------------------------------------------------------------
LAMMPS_IN = """units si
atom_style hybrid sphere molecular
atom_modify map array
boundary f f f
region box block -%(L)g %(L)g -%(L)g %(L)g -%(L)g %(L)g
region ins block -%(l)g %(l)g -%(l)g %(l)g -%(l)g %(l)g
create_box 1 box
molecule clump clump.mol
pair_style zero %(cut)g
pair_coeff * *
comm_modify cutoff %(cut)g
timestep 1e-9
fix rigid all rigid/small molecule mol clump
fix ins all deposit 1 0 1 12345 region ins mol clump rigid rigid id max
thermo_style custom step atoms
compute_modify thermo_temp dynamic/dof yes
compute r all rigid/local rigid mass inertiax inertiay inertiaz
dump d all local 1 body.dump c_r[1] c_r[2] c_r[3] c_r[4]
dump_modify d format float %%.17g
run 1
"""


def lammps(case, workdir, want):
    exe = need("lmp")
    if case == "deposit_molecules":
        return lammps_deposit(workdir, want, exe)
    s = want["length_scale"]
    with open(os.path.join(workdir, "in.clump"), "w") as f:
        f.write(LAMMPS_IN % {"L": 20 * s, "l": s, "cut": 5 * s})
    rc, out = run([exe, "-in", "in.clump", "-log", "log.lammps", "-screen", "screen.txt"], workdir)
    dump = os.path.join(workdir, "body.dump")
    if rc != 0 or not os.path.exists(dump):
        print(out)
        print(open(os.path.join(workdir, "screen.txt")).read() if os.path.exists(os.path.join(workdir, "screen.txt")) else "")
        fail("lmp exited with %d" % rc)
    lines = open(dump).read().split("ITEM: ENTRIES")[-1].strip().splitlines()[1:]
    rows = [[float(x) for x in l.split()] for l in lines if l.strip()]
    if len(rows) != 1:
        fail("expected one rigid body in the dump, found %d" % len(rows))
    r = rows[0]
    ok = check("mass", r[0], want["mass"], 1e-9)
    for i, m in enumerate(sorted(r[1:4])):
        ok &= check("moment %d" % (i + 1), m, want["moment%d" % (i + 1)], 1e-9)
    return ok


# Gravity deposition of three rigid/small clumps inserted one by one by fix deposit (one per template of a
# molecule set) onto a granular floor inside granular side walls; Hookean contacts with normal damping.
# 'reinit no' keeps the molecule files' mass and inertia through the second run command (the default
# recomputes them from the atoms). Bounded: a fixed step count and 'timer timeout'.
LAMMPS_DEPOSIT = """units si
atom_style hybrid sphere molecular
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
variable R equal %(R).17g
variable L equal 3*${R}
variable H equal 12*${R}
region box block -${L} ${L} -${L} ${L} -${R} ${H} units box
create_box 1 box
molecule set clump_1.mol clump_2.mol clump_3.mol
variable kn equal %(kn).17g
variable gn equal %(gn).17g
pair_style gran/hooke/history ${kn} NULL ${gn} NULL 0.5 1
pair_coeff * *
neigh_modify exclude molecule/intra all
neighbor ${R} bin
fix rigid all rigid/small molecule mol set reinit no
fix grav all gravity 9.81 vector 0 0 -1
fix floor all wall/gran hooke/history ${kn} NULL ${gn} NULL 0.5 1 zplane 0 NULL
fix sidex all wall/gran hooke/history ${kn} NULL ${gn} NULL 0.5 1 xplane -${L} ${L}
fix sidey all wall/gran hooke/history ${kn} NULL ${gn} NULL 0.5 1 yplane -${L} ${L}
region r1 block -0.2 0.2 -0.2 0.2 2.5 2.6
region r2 block -0.2 0.2 -0.2 0.2 5.0 5.1
region r3 block -0.2 0.2 -0.2 0.2 7.5 7.6
fix d1 all deposit 1 0 1 10007 region r1 mol set molfrac 1 0 0 rigid rigid id max units lattice
fix d2 all deposit 1 0 1 10009 region r2 mol set molfrac 0 1 0 rigid rigid id max units lattice
fix d3 all deposit 1 0 1 10037 region r3 mol set molfrac 0 0 1 rigid rigid id max units lattice
timestep %(dt).17g
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
variable vmax equal c_vmax
thermo_style custom step atoms c_vmax
thermo 20000
fix rest all halt 5000 v_vmax < %(v_rest).17g error continue
timer timeout %(max_seconds)d
run %(max_steps)d
compute r all rigid/local rigid mass inertiax inertiay inertiaz
dump d all local 1 body.dump c_r[1] c_r[2] c_r[3] c_r[4]
dump_modify d format float %%.17g
dump a all custom 1 atoms.dump id mol x y z radius vx vy vz mass
dump_modify a format float %%.17g
run 0
"""


def lammps_deposit(workdir, want, exe):
    R = want["radius"]
    m = min(want["mass%d" % k] for k in range(3))
    M = want["total_mass"]
    kn = 20 * M * 9.81 / (1e-3 * R)        # all the weight squeezes a contact by 0.05 % of R
    gn = 2 * (kn / m) ** 0.5                # critical damping of the lightest body (gamma_n = damping / m_eff)
    dt = 0.05 * (m / kn) ** 0.5
    v_ref = (2 * 9.81 * 7.5 * R) ** 0.5     # speed after falling from the highest insertion region
    with open(os.path.join(workdir, "in.deposit"), "w") as f:
        # lattice units of the insertion regions are R
        f.write(LAMMPS_DEPOSIT.replace("create_box 1 box\n", "create_box 1 box\nlattice sc %.17g\n" % R)
                % {"R": R, "kn": kn, "gn": gn, "dt": dt, "max_steps": 1000000, "max_seconds": 50, "v_rest": 1e-4 * v_ref})
    rc, out = run([exe, "-in", "in.deposit", "-log", "log.lammps", "-screen", "screen.txt"], workdir, timeout=300)
    screen = open(os.path.join(workdir, "screen.txt")).read() if os.path.exists(os.path.join(workdir, "screen.txt")) else ""
    bodies, atoms = os.path.join(workdir, "body.dump"), os.path.join(workdir, "atoms.dump")
    if rc != 0 or not os.path.exists(bodies) or not os.path.exists(atoms):
        print(out + screen[-3000:])
        fail("lmp exited with %d" % rc)
    steps = re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", screen)
    print("LAMMPS ran %s steps of %.3g s" % (steps[0] if steps else "?", dt))
    rows = [[float(x) for x in l.split()] for l in open(bodies).read().split("ITEM: ENTRIES")[-1].strip().splitlines()[1:] if l.strip()]
    arows = [[float(x) for x in l.split()] for l in open(atoms).read().split("ITEM: ATOMS")[-1].strip().splitlines()[1:] if l.strip()]
    ok = check("rigid bodies", len(rows), 3, 0)
    ok &= check("atoms", len(arows), sum(want["spheres%d" % k] for k in range(3)), 0)
    ok &= check("total mass (atoms)", sum(a[9] for a in arows), M, 1e-12)
    ok &= check("total mass (bodies)", sum(r[0] for r in rows), M, 1e-12)
    for r in rows:  # the templates have distinct masses: match each body to its template by mass
        k = min(range(3), key=lambda j: abs(r[0] - want["mass%d" % j]))
        ok &= check("body (template %d) mass" % (k + 1), r[0], want["mass%d" % k], 1e-12)
        for i, v in enumerate(sorted(r[1:4])):
            ok &= check("body (template %d) moment %d" % (k + 1, i + 1), v, want["moment%d_%d" % (k, i + 1)], 1e-9)
    L = 3 * R
    zmin = min(a[4] - a[5] for a in arows)
    xymax = max(max(abs(a[2]), abs(a[3])) + a[5] for a in arows)
    vmax = max((a[6] ** 2 + a[7] ** 2 + a[8] ** 2) ** 0.5 for a in arows)
    print("lowest sphere bottom %.3e R, largest |x|,|y| + r %.4g R (walls at 3 R), fastest atom %.3e (1e-3 v_ref = %.3e)"
          % (zmin / R, xymax / R, vmax, 1e-3 * v_ref))
    ok &= zmin > -0.01 * R and xymax < L + 0.01 * R and vmax < 1e-3 * v_ref
    for mol in sorted({a[1] for a in arows}):  # every body's centroid above the floor
        zs = [a[4] for a in arows if a[1] == mol]
        ok &= sum(zs) / len(zs) > 0
    return ok


# --- LIGGGHTS ---------------------------------------------------------------------------------------------
LIGGGHTS_IN = """atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -10 10 -10 10 -10 10 units box
create_box 1 reg
neighbor 0.5 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
include clump.liggghts
"""


# Gravity deposition of the three multisphere templates, one insert/pack each (its own distribution, so
# one body per template) onto five granular wall planes; Hertz contacts, restitution 0.3. Runs in chunks
# until the fastest atom is below 1e-4 of the impact speed, at most max_chunks chunks. Every seed is a
# prime > 10000 (LIGGGHTS aborts without a message otherwise).
LIGGGHTS_DEPOSIT = """atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
variable R equal %(R).17g
variable L equal 3*${R}
variable H equal 12*${R}
region reg block -${L} ${L} -${L} ${L} -${R} ${H} units box
create_box 1 reg
neighbor ${R} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep %(dt).17g
include clump.liggghts
fix pdA all particledistribution/discrete 32452843 1 pts1 1.0
fix pdB all particledistribution/discrete 32452867 1 pts2 1.0
fix pdC all particledistribution/discrete 32452883 1 pts3 1.0
fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane -${L}
fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane ${L}
fix yw1 all wall/gran model hertz tangential history primitive type 1 yplane -${L}
fix yw2 all wall/gran model hertz tangential history primitive type 1 yplane ${L}
fix ms all multisphere
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
region i1 block -${L} ${L} -${L} ${L} $(2*v_R) $(4.2*v_R) units box
region i2 block -${L} ${L} -${L} ${L} $(4.4*v_R) $(6.6*v_R) units box
region i3 block -${L} ${L} -${L} ${L} $(6.8*v_R) $(9*v_R) units box
fix ins1 all insert/pack seed 32452919 distributiontemplate pdA maxattempt 500 insert_every once overlapcheck yes all_in yes vel constant 0 0 0 region i1 particles_in_region 1
fix ins2 all insert/pack seed 32452909 distributiontemplate pdB maxattempt 500 insert_every once overlapcheck yes all_in yes vel constant 0 0 0 region i2 particles_in_region 1
fix ins3 all insert/pack seed 32452921 distributiontemplate pdC maxattempt 500 insert_every once overlapcheck yes all_in yes vel constant 0 0 0 region i3 particles_in_region 1
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
compute vmax all reduce max v_speed
variable vmax equal c_vmax
thermo_style custom step atoms c_vmax
thermo %(chunk)d
variable n loop %(max_chunks)d
label chunk
run %(chunk)d
if "${vmax} < %(v_rest).17g" then "jump SELF done"
next n
jump SELF chunk
label done
dump a all custom 1 atoms.dump id type x y z radius vx vy vz mass
dump_modify a format "%%d %%d %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g %%.17g"
run 0
"""


def liggghts_deposit(workdir, want, exe):
    R = want["radius"]
    r = min(want["min_radius%d" % k] for k in range(3))
    E, nu, rho = 1e7, 0.3, 2650.0
    G = E / (2 * (1 + nu))
    dt = 0.2 * 3.141592653589793 * r * (rho / G) ** 0.5 / (0.1631 * nu + 0.8766)  # 20 % of the Rayleigh time
    v_ref = (2 * 9.81 * 9 * R) ** 0.5
    with open(os.path.join(workdir, "in.deposit"), "w") as f:
        f.write(LIGGGHTS_DEPOSIT % {"R": R, "dt": dt, "chunk": 10000, "max_chunks": 300, "v_rest": 1e-4 * v_ref})
    rc, out = run([exe, "-in", "in.deposit", "-log", "log.liggghts"], workdir, timeout=300)
    log = open(os.path.join(workdir, "log.liggghts")).read() if os.path.exists(os.path.join(workdir, "log.liggghts")) else ""
    atoms = os.path.join(workdir, "atoms.dump")
    if rc != 0 or not os.path.exists(atoms):
        print(out[-3000:] + log[-3000:])
        fail("liggghts exited with %d" % rc)
    steps = sum(int(x) for x in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log))
    print("LIGGGHTS ran %d steps of %.3g s" % (steps, dt))
    arows = [[float(x) for x in l.split()] for l in open(atoms).read().split("ITEM: ATOMS")[-1].strip().splitlines()[1:] if l.strip()]
    ok = check("atoms", len(arows), sum(want["spheres%d" % k] for k in range(3)), 0)
    # A multisphere atom carries its body's mass: the bodies are the distinct masses, one per template.
    masses = sorted({a[9] for a in arows})
    ok &= check("bodies", len(masses), 3, 0)
    ok &= check("total mass (bodies)", sum(masses), want["total_mass"], 1e-12)
    for k in range(3):
        n = sum(1 for a in arows if abs(a[9] - want["mass%d" % k]) <= 1e-12 * want["mass%d" % k])
        ok &= check("atoms of template %d's mass" % (k + 1), n, want["spheres%d" % k], 0)
    # LIGGGHTS reports each template's mass and principal moments in its log (7 digits).
    found = re.findall(r"mass = (\S+),.*?Principal moments of inertia_: (\S+), (\S+), (\S+)", log, re.S)
    ok &= check("templates in the log", len(found), 3, 0)
    for k, g in enumerate(found[:3]):
        ok &= check("template %d mass (log)" % (k + 1), float(g[0]), want["mass%d" % k], 1e-6)
        for i, v in enumerate(sorted(float(x) for x in g[1:])):
            ok &= check("template %d moment %d (log)" % (k + 1, i + 1), v, want["moment%d_%d" % (k, i + 1)], 1e-6)
    L = 3 * R
    zmin = min(a[4] - a[5] for a in arows)
    xymax = max(max(abs(a[2]), abs(a[3])) + a[5] for a in arows)
    vmax = max((a[6] ** 2 + a[7] ** 2 + a[8] ** 2) ** 0.5 for a in arows)
    print("lowest sphere bottom %.3e R, largest |x|,|y| + r %.4g R (walls at 3 R), fastest atom %.3e (1e-3 v_ref = %.3e)"
          % (zmin / R, xymax / R, vmax, 1e-3 * v_ref))
    ok &= zmin > -0.01 * R and xymax < L + 0.01 * R and vmax < 1e-3 * v_ref
    return ok


def liggghts(case, workdir, want):
    exe = need("liggghts")
    if case == "deposit_multisphere":
        return liggghts_deposit(workdir, want, exe)
    with open(os.path.join(workdir, "in.clump"), "w") as f:
        f.write(LIGGGHTS_IN)
    rc, out = run([exe, "-in", "in.clump", "-log", "log.liggghts"], workdir, timeout=300)
    log = open(os.path.join(workdir, "log.liggghts")).read() if os.path.exists(os.path.join(workdir, "log.liggghts")) else ""
    m = re.search(r"mass = (\S+),", log)
    p = re.search(r"Principal moments of inertia_: (\S+), (\S+), (\S+)", log)
    if rc != 0 or not m or not p:
        print(out)
        fail("liggghts exited with %d; template properties not found in log.liggghts" % rc)
    tol = 1e-6 if case.endswith("exact") else 5e-3  # %e prints 7 digits; Monte Carlo with ntry 1e7
    ok = check("mass", float(m.group(1)), want["mass"], tol)
    for i, v in enumerate(sorted(float(x) for x in p.groups())):
        ok &= check("moment %d" % (i + 1), v, want["moment%d" % (i + 1)], tol)
    return ok


# --- CalculiX ---------------------------------------------------------------------------------------------
CCX_STEP = """*BOUNDARY
%(nset)s, 1, 3
*STEP
*STATIC
*EL PRINT, ELSET=%(elset)s, TOTALS=ONLY
EVOL, EMAS
*END STEP
"""


def calculix(case, workdir, want):
    exe = need("ccx")
    inp = open(os.path.join(workdir, "mesh.inp")).read()
    elset = re.search(r"ELSET=(\w+)", inp).group(1)
    nset = re.search(r"NSET=(\w+)", inp).group(1)
    with open(os.path.join(workdir, "job.inp"), "w") as f:
        f.write(inp + CCX_STEP % {"nset": nset, "elset": elset})
    rc, out = run([exe, "-i", "job"], workdir, timeout=300)
    dat = os.path.join(workdir, "job.dat")
    text = open(dat).read() if os.path.exists(dat) else ""
    vol = re.search(r"total volume[^\n]*\n\s*\n?\s*(\S+)", text)
    mas = re.search(r"total mass[^\n]*\n\s*\n?\s*(\S+)", text)
    if rc != 0 or not vol or not mas:
        print(out[-3000:])
        print(text[-2000:])
        fail("ccx exited with %d; EVOL/EMAS totals not found in job.dat" % rc)
    ok = check("volume (EVOL)", float(vol.group(1)), want["volume"], 1e-6)
    ok &= check("mass (EMAS)", float(mas.group(1)), want["mass"], 1e-6)
    print("(tetrahedra volume / surface volume = %.9f)" % (want["volume"] / want["surface_volume"]))
    return ok


# --- VTK --------------------------------------------------------------------------------------------------
def vtk(case, workdir, want):
    try:
        import vtk as v
    except ImportError:
        print("SKIP: the vtk Python module is not installed (python3-vtk9)")
        sys.exit(SKIP)
    if case.startswith("polydata"):
        r = v.vtkPolyDataReader()
        r.SetFileName(os.path.join(workdir, "mesh.vtk"))
        r.Update()
        if r.GetOutput().GetNumberOfCells() == 0:
            fail("VTK read no cells")
        mp = v.vtkMassProperties()
        mp.SetInputConnection(r.GetOutputPort())
        mp.Update()
        ok = check("volume", mp.GetVolume(), want["volume"], 1e-9)
        ok &= check("area", mp.GetSurfaceArea(), want["area"], 1e-9)
        return ok
    r = v.vtkPolyDataReader()
    r.SetFileName(os.path.join(workdir, "clumps.vtk"))
    r.ReadAllScalarsOn()
    r.Update()
    pd = r.GetOutput()
    rad = pd.GetPointData().GetArray("radius")
    cid = pd.GetPointData().GetArray("clump_id")
    if rad is None or cid is None:
        fail("radius or clump_id array missing")
    n = pd.GetNumberOfPoints()
    ok = check("points", n, want["points"], 0)
    ok &= check("vertex cells", pd.GetNumberOfVerts(), want["points"], 0)
    ok &= check("radius sum", sum(rad.GetValue(i) for i in range(n)), want["radius_sum"], 1e-12)
    ok &= check("clump_id sum", sum(cid.GetValue(i) for i in range(n)), want["clump_id_sum"], 0)
    return ok


ENGINES = {"yade": yade, "lammps": lammps, "liggghts": liggghts, "calculix": calculix, "vtk": vtk}


def main():
    if len(sys.argv) != 5:
        print(__doc__)
        return 1
    engine, case, fixture, workdir = sys.argv[1:]
    if engine not in ENGINES:
        fail("unknown engine " + engine)
    # Skip before writing anything when the engine is absent.
    binary = {"yade": "yade", "lammps": "lmp", "liggghts": "liggghts", "calculix": "ccx"}.get(engine)
    if binary:
        need(binary)
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    fixture_case = case.rsplit("_disc", 1)[0]
    rc, out = run([fixture, fixture_case, workdir], workdir)
    if rc == SKIP:
        print(out)
        sys.exit(SKIP)
    if rc != 0:
        print(out)
        fail("the fixture program failed")
    ok = ENGINES[engine](case, workdir, expected(workdir))
    if not ok:
        fail("the engine disagrees with grainshape")
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
