"""Bodies for YADE from grainshape objects, without files (docs/python.md, "YADE").

Run inside YADE's Python, which on Debian 12 (yade 2023.02) is the system python3, so the module built
for /usr/bin/python3 imports there:

    PYTHONPATH=build/python yade -n -x script.py

    import grainshape as gs, grainshape.yade as gy
    c = gs.generate_clump(gs.read("rock.ply")[0].mesh, "optimised", spheres=8)
    cid, ids = gy.clump_bodies(c, scale=1e-3, density=2650)   # mm -> m

The masses and inertia are those of the solid, as the export module writes them (docs/export.md): a
clump's mass is the exact union's and its inertia the union's tensor about YADE's clump centre (the
centroid YADE takes from the spheres; the parallel-axis shift moves the exact tensor there) in YADE's
clump axes, of which YADE keeps the diagonal — what export's write_yade_clump_script does. A Polyhedra
body is convex (YADE takes the hull of its vertices): it gets the hull's vertices, and YADE computes the
mass and inertia of that polyhedron exactly. A PotentialParticle body (Boon et al. 2013; Debian's YADE
has PotentialParticle, not PotentialBlock) gets the planes, r, R and k that the export module derives
for its yade-potential-particle script (export/yade.h: the hull in its principal frame, coplanar faces
merged, r a fraction of the smallest plane distance, R a multiple of the circumradius), taken from the
library without a file, and the hull's exact volume and principal inertia, as that script sets them.
"""

import numpy as np

from ._grainshape import InvalidInputError
from ._grainshape import clump as _clump
from ._grainshape import core as _core
from ._grainshape import export as _export


def _yade():
    from yade import utils
    from yade.wrapper import FrictMat, Omega, PolyhedraMat

    try:
        from yade.minieigenHP import Matrix3, Vector3
    except ImportError:  # older YADE builds
        from minieigen import Matrix3, Vector3
    return utils, Omega(), FrictMat, PolyhedraMat, Vector3, Matrix3


def _material(O, material, density, make):
    if material is not None:
        if isinstance(material, int):
            material = O.materials[material]
        return material
    if density is None:
        raise InvalidInputError("yade: give a material or a density (mass per unit volume in YADE's units)")
    m = make(density=float(density), label="grainshape")
    O.materials.append(m)
    return m


def clump_bodies(clump, material=None, *, density=None, scale=1.0, exact=True):
    """Append a grainshape.Clump to O.bodies as one YADE clump; returns (clump id, member ids).

    scale multiplies centres and radii (1e-3: millimetres to metres). Without ``material`` a FrictMat of
    ``density`` is made. With ``exact`` the clump's mass and inertia are replaced by the exact union's
    (module docstring); otherwise YADE's own sums of the spheres stay."""
    utils, O, FrictMat, _, Vector3, Matrix3 = _yade()
    mat = _material(O, material, density, FrictMat)
    s = float(scale)
    c = _clump.Clump(np.asarray(clump.centres) * s, np.asarray(clump.radii) * s)
    spheres = [utils.sphere(Vector3(*map(float, x)), float(r), material=mat) for x, r in zip(c.centres, c.radii)]
    cid, ids = O.bodies.appendClumped(spheres, discretization=0)
    if exact:
        u = _clump.union_properties(c, float(mat.density))
        b = O.bodies[cid]
        pos = np.array([b.state.pos[i] for i in range(3)])
        d = pos - np.asarray(u.centroid)
        J = np.asarray(u.inertia) + u.mass * (d.dot(d) * np.eye(3) - np.outer(d, d))  # about YADE's centre
        Q = b.state.ori.toRotationMatrix()
        R = np.array([[Q[i, j] for j in range(3)] for i in range(3)])
        local = R.T @ J @ R
        b.state.mass = float(u.mass)
        b.state.inertia = Vector3(float(local[0, 0]), float(local[1, 1]), float(local[2, 2]))
    return cid, list(ids)


def polyhedron_body(mesh, material=None, *, density=None, scale=1.0, fixed=False):
    """Append a YADE Polyhedra body of a mesh's convex hull (YADE's Polyhedra are convex); returns its id.

    ``mesh`` is a grainshape.Mesh or Particle; scale multiplies the coordinates. Without ``material`` a
    PolyhedraMat of ``density`` is made."""
    utils, O, _, PolyhedraMat, Vector3, _ = _yade()
    mat = _material(O, material, density, PolyhedraMat)
    m = mesh.mesh if isinstance(mesh, _core.Particle) else mesh
    hull = _core.convex_hull(m).mesh
    vertices = [Vector3(*map(float, v)) for v in np.asarray(hull.V) * float(scale)]
    return O.bodies.append(utils.polyhedron(vertices, fixed=bool(fixed), material=mat))


def potential_particle_body(mesh, material=None, *, density=None, scale=1.0, r_fraction=0.5, R_factor=1.0, k=0.3,
                            place=True, fixed=False):
    """Append a YADE PotentialParticle body of a mesh's convex hull; returns (body id, shape).

    ``shape`` is the grainshape.export.PotentialShape the body was made of (planes a, b, c, d in the
    particle's principal frame, r, R, k, volume, mass, principal moments). r_fraction, R_factor and k
    are the export's PotentialShapeOptions (docs/export.md). With ``place`` the body sits where the
    mesh is (centroid and principal axes), else at the origin in its principal frame. Without
    ``material`` a FrictMat of ``density`` is made; the body's mass and inertia are the hull's exact
    values for the material's density. Raises InvalidInputError for a mesh whose hull encloses no
    volume, or options outside their ranges (r_fraction in (0, 1), R_factor >= 1, k in [0, 1))."""
    utils, O, FrictMat, _, Vector3, Matrix3 = _yade()
    from yade.wrapper import Body, PotentialParticle

    try:
        from yade.minieigenHP import Quaternion
    except ImportError:
        from minieigen import Quaternion
    mat = _material(O, material, density, FrictMat)
    m = mesh.mesh if isinstance(mesh, _core.Particle) else mesh
    o = _export.ExportOptions()
    o.input_unit = _export.LengthUnit.m
    o.output_unit = _export.LengthUnit.m
    o.density = float(mat.density)
    so = _export.PotentialShapeOptions()
    so.r_fraction, so.R_factor, so.k = float(r_fraction), float(R_factor), float(k)
    (shape, info), = _export.potential_shapes([_core.Particle(_core.scaled(m, float(scale)), "grain")], o, so)[0]
    b = Body()
    h = shape.R / so.R_factor  # the circumradius, the export script's halfsize
    box = Vector3(h, h, h)
    b.shape = PotentialParticle(k=shape.k, r=shape.r, R=shape.R, a=list(shape.a), b=list(shape.b), c=list(shape.c),
                                d=list(shape.d), isBoundary=False, color=[0.7, 0.6, 0.5], AabbMinMax=True,
                                minAabb=box, maxAabb=box, minAabbRotated=box, maxAabbRotated=box, fixedNormal=False)
    # _commonBodySetup multiplies the geometric volume and inertia by the material's density.
    geometric = Vector3(*[float(v) / o.density for v in shape.principal_moments])
    pos = Vector3(*map(float, info.pose.translation)) if place else Vector3(0, 0, 0)
    utils._commonBodySetup(b, float(shape.volume), geometric, material=mat, pos=pos, fixed=bool(fixed))
    if place:
        Rm = np.asarray(info.pose.rotation)
        b.state.ori = Quaternion(Matrix3(*[float(v) for v in Rm.reshape(-1)]))
    return O.bodies.append(b), shape
