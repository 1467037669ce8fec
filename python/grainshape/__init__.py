"""grainshape: the shape of 3-D particles, and models of them for DEM/FEM (docs/python.md).

The C++ library's modules are submodules of the extension (``grainshape.core``, ``grainshape.form``,
``grainshape.roundness``, ``grainshape.roughness``, ``grainshape.clump``, ``grainshape.export``,
``grainshape.imaging``, ``grainshape.fidelity``, ``grainshape.analysis``) with the C++ names, option
structs and result structs. The functions below are the short way in: numpy arrays and keyword options.

    import grainshape as gs
    particles = gs.read("examples/grains/rock_001.ply")
    a = gs.analyse(particles[0], dims=["min_volume", "lsq"])
    a.mass.volume, a.to_dict()["form"]

Heavy calls release the GIL: a ThreadPoolExecutor over particles runs them in parallel.
"""

from ._grainshape import Error, InvalidInputError, IOError, SolverError, TopologyError  # noqa: A004
from ._grainshape import analysis, clump, core, fidelity, form, imaging, roughness, roundness
from ._grainshape import export  # noqa: F401  (a submodule; the function is write_export)
from ._analysis import Analysis, analyse, analysis_options, as_particle

Mesh = core.Mesh
Particle = core.Particle
Clump = clump.Clump
HeightMap = roughness.HeightMap
Profile = roughness.Profile

# IOError is not in __all__: a star import would shadow the built-in IOError (OSError) with this subclass.
__all__ = [
    "Error", "InvalidInputError", "TopologyError", "SolverError",
    "Mesh", "Particle", "Clump", "HeightMap", "Profile", "Analysis",
    "read", "load", "image_particles", "read_mesh", "write_mesh",
    "check_mesh", "mass_properties", "convex_hull", "characterise", "analyse", "analysis_options",
    "generate_clump", "union_properties", "read_clump", "write_clump", "clump_quality",
    "write_export", "export_targets", "tetrahedralise", "roughness_chain", "decimate", "hausdorff_distance",
    "select_faces", "select_spheres",
    "core", "form", "roundness", "roughness", "clump", "export", "imaging", "fidelity", "analysis",
]


def _mesh(obj):
    """A Mesh from a Mesh, a Particle or a (V, F) pair."""
    if isinstance(obj, core.Mesh):
        return obj
    if isinstance(obj, core.Particle):
        return obj.mesh
    if isinstance(obj, tuple) and len(obj) == 2:
        return core.Mesh(*obj)
    raise TypeError(f"expected a grainshape.Mesh, Particle or (V, F) pair, got {type(obj).__name__}")


# ---------------------------------------------------------------------------------------------- input


def _load_options(voxel_size=None, min_voxels=1, labels=None, surface="smooth", reconstruction="advancing_front",
                  neighbours=18, remove_isolated_vertices=False):
    o = imaging.LoadParticlesOptions()
    if voxel_size is not None:
        vs = [float(voxel_size)] * 3 if isinstance(voxel_size, (int, float)) else [float(v) for v in voxel_size]
        if len(vs) != 3:
            raise InvalidInputError(f"voxel_size: expected 1 or 3 values, got {len(vs)}")
        o.voxel_size = vs
    o.surfaces.min_voxels = int(min_voxels)
    if labels is not None:
        o.surfaces.labels = [int(x) for x in labels]
    o.surfaces.surface.method = imaging.SurfaceMethod(surface)
    o.reconstruction.method = imaging.ReconstructionMethod(reconstruction)
    o.reconstruction.neighbours = int(neighbours)
    o.remove_isolated_vertices = bool(remove_isolated_vertices)
    return o


def load(path, **options):
    """Every particle of any input (imaging/load_particles.h) with its provenance: an
    imaging.ParticleInput (kind, particles, info, warnings). Options as read()."""
    return imaging.load_particles(str(path), _load_options(**options))


def read(path, **options):
    """The particles of a surface mesh, labelled image, tetrahedral mesh or point cloud, as a list of
    Particle (imaging/load_particles.h). Options: voxel_size (1 or 3 values), min_voxels, labels,
    surface ("smooth", "thin_plate", "staircase"), reconstruction ("advancing_front", "hull"),
    neighbours, remove_isolated_vertices (default False, as the CLI: analyse counts isolated vertices
    in the check and leaves them out of everything else)."""
    return list(load(path, **options).particles)


def image_particles(labels, voxel_size=1.0, origin=(0.0, 0.0, 0.0), *, min_voxels=1, only=None, background=0,
                    surface="smooth", source=""):
    """The particles of a labelled image held in numpy, ``labels[z, y, x]`` (how a TIFF stack or
    MetaImage reads into numpy): one smooth surface per label, named "label N" (imaging/label_surfaces.h).
    voxel_size is 1 or 3 values (x, y, z), origin the position of voxel (0, 0, 0)'s centre; ``only``
    keeps those labels."""
    vs = [float(voxel_size)] * 3 if isinstance(voxel_size, (int, float)) else [float(v) for v in voxel_size]
    if len(vs) != 3:
        raise InvalidInputError(f"voxel_size: expected 1 or 3 values, got {len(vs)}")
    o = imaging.LabelSurfaceOptions()
    o.min_voxels = int(min_voxels)
    if only is not None:
        o.labels = [int(x) for x in only]
    o.background = int(background)
    o.surface.method = imaging.SurfaceMethod(surface)
    return list(imaging.label_particles(labels, vs, [float(x) for x in origin], source, o))


def read_mesh(path, **options):
    """One mesh of a file (core/io.h; options weld_identical, keep_normals, isolate_assimp)."""
    return core.read_mesh(str(path), **options)


def write_mesh(path, mesh, ascii=False, write_normals=True):
    """Write a mesh; the format from the extension (ASCII or binary for STL and PLY)."""
    core.write_mesh(str(path), _mesh(mesh), core.Encoding.ascii if ascii else core.Encoding.default, write_normals)


# --------------------------------------------------------------------------------------- core, form


def check_mesh(mesh, self_intersections=True):
    """Topology and geometry checks (core/checks.h): a MeshCheck."""
    o = core.CheckOptions()
    o.self_intersections = bool(self_intersections)
    return core.check_mesh(_mesh(mesh), o)


def mass_properties(mesh, density=1.0, exact=False):
    """Volume, area, mass, centroid, inertia about the centroid, principal moments and axes."""
    o = core.MassPropertiesOptions()
    o.density = float(density)
    o.arithmetic = core.Arithmetic.exact if exact else core.Arithmetic.double
    return core.mass_properties(_mesh(mesh), o)


def convex_hull(mesh_or_points):
    """Exact convex hull (core/convex_hull.h) of a mesh or of an n×3 array of points."""
    if isinstance(mesh_or_points, (core.Mesh, core.Particle, tuple)):
        return core.convex_hull(_mesh(mesh_or_points))
    return core.convex_hull_of_points(mesh_or_points)


def characterise(mesh, dims=("min_volume",), obb=(), ellipsoids=(), bounding_sphere=True, inscribed_sphere=True,
                 orientation_tensor=True, density=1.0, exact=False, obb_work_budget=1_000_000, obb_tolerance=1e-9,
                 from_vertices=True, reorient_inward=True):
    """The form alone (form/characterise.h): a FormReport with boxes, ellipsoids, spheres, orientation
    tensor and one FormIndices per dimension source. Options as analysis_options()."""
    o = analysis_options(dims=dims, obb=obb, ellipsoids=ellipsoids, bounding_sphere=bounding_sphere,
                         inscribed_sphere=inscribed_sphere, orientation_tensor=orientation_tensor,
                         obb_work_budget=obb_work_budget, obb_tolerance=obb_tolerance, roundness=False)
    co = o.form
    co.mass.density = float(density)
    co.mass.arithmetic = core.Arithmetic.exact if exact else core.Arithmetic.double
    co.from_vertices = bool(from_vertices)
    co.reorient_inward = bool(reorient_inward)
    return form.characterise(_mesh(mesh), co)


# ------------------------------------------------------------------------------------------- clumps

_CLUMP_OPTIONS = {"favier": "favier", "fm": "ferellec_mcdowell", "edt": "edt", "optimised": "optimised"}


def generate_clump(mesh, method="optimised", spheres=None, **method_options):
    """A sphere clump of a closed, outward mesh (clump/generate_clump.h) by method "favier", "fm",
    "edt" or "optimised"; ``spheres`` sets the sphere count (the cap for fm and edt), other keywords
    are fields of that method's options (e.g. div=40 for edt, seed=3 for optimised)."""
    m = clump.ClumpMethod(method) if isinstance(method, str) else method
    o = clump.ClumpGeneratorOptions()
    if spheres is not None:
        if int(spheres) < 1:
            raise InvalidInputError(f"spheres must be >= 1, got {spheres}")
        o.set_spheres(int(spheres))
    part = getattr(o, _CLUMP_OPTIONS[m.name])
    for k, v in method_options.items():
        if k.startswith("_") or not hasattr(part, k):
            fields = ", ".join(n for n in dir(part) if not n.startswith("_"))
            raise TypeError(f"generate_clump: '{k}' is not an option of method {m.name} (options: {fields})")
        setattr(part, k, v)
    return clump.generate_clump(_mesh(mesh), m, o)


def union_properties(c, density=1.0):
    """Exact volume, centroid and inertia of the union of a clump's spheres (clump/union_properties.h)."""
    return clump.union_properties(c, float(density))


def clump_quality(c, particle, grid_resolution=128, surface_resolution=64):
    """How well a clump represents its particle (clump/clump_quality.h): exact union vs mesh volume,
    moments and centroid, grid overlap volumes at ``grid_resolution`` voxels along the longest edge,
    Hausdorff distances to the clump surface (``surface_resolution``), dimensions and Angelidakis indices.
    The CLI's clump JSON holds the same numbers (its inertia_errors are moment_errors here)."""
    o = clump.ClumpQualityOptions()
    o.grid_resolution = int(grid_resolution)
    o.surface.resolution = int(surface_resolution)
    return clump.clump_quality(c, _mesh(particle), o)


def read_clump(path):
    """A clump from x,y,z,r lines (CLUMP's CSV layout, clump/clump.h)."""
    return clump.read_clump_csv(str(path))


def write_clump(c, path):
    clump.write_clump_csv(c, str(path))


# ------------------------------------------------------------------------------------------- export


def export_targets():
    """Every export target (name, takes_meshes, takes_clumps, suffix, description), docs/export.md."""
    return list(export.export_targets())


def write_export(target, path, particles=(), clumps=(), *, input_unit, density, output_unit="m", original_pose=False,
                 name="grain", target_options=None):
    """Write particles (Mesh or Particle) and/or clumps for an export target by name ("yade-clumps",
    "lammps", "vtk", ...; export/targets.h). input_unit ("m" or "mm") and density (per output unit
    volume) are required, as in C++. Returns the ExportReport (per particle: pose, volume, mass,
    principal moments; the files written)."""
    o = export.ExportOptions()
    unit = export.parse_length_unit(input_unit) if isinstance(input_unit, str) else input_unit
    if unit is None:
        raise InvalidInputError(f"input_unit: expected 'm' or 'mm', got {input_unit!r}")
    o.input_unit = unit
    out = export.parse_length_unit(output_unit) if isinstance(output_unit, str) else output_unit
    if out is None:
        raise InvalidInputError(f"output_unit: expected 'm' or 'mm', got {output_unit!r}")
    o.output_unit = out
    o.density = float(density)
    o.original_pose = bool(original_pose)
    o.name = name
    if isinstance(particles, (core.Mesh, core.Particle)):
        particles = [particles]
    if isinstance(clumps, clump.Clump):
        clumps = [clumps]
    ps = [as_particle(p) for p in particles]
    return export.write_export(target, ps, list(clumps), str(path), o,
                               target_options if target_options is not None else export.ExportTargetOptions())


def tetrahedralise(mesh, element_size=-1.0, facet_distance=-1.0, radius_edge_ratio=3.0, lloyd=False, seed=0,
                   max_elements=1e7):
    """Tetrahedra of the solid a closed, outward mesh bounds (export/tetrahedral_mesh.h; CGAL Mesh_3), as the
    abaqus export meshes it: an export.TetrahedralMesh with V (n×3) and T (m×4, positively oriented).
    element_size bounds the circumradius (≤ 0: 1/10 of the bounding-box diagonal), facet_distance the
    surface deviation (≤ 0: element_size/10). Deterministic for a seed."""
    o = export.TetrahedralMeshOptions()
    o.element_size = float(element_size)
    o.facet_distance = float(facet_distance)
    o.radius_edge_ratio = float(radius_edge_ratio)
    o.lloyd = bool(lloyd)
    o.seed = int(seed)
    o.max_elements = float(max_elements)
    return export.tetrahedralise(_mesh(mesh), o)


# ---------------------------------------------------------------------------------------- roughness


def _chain_options(form_type="plane", degree=2, lambda_s=0.0, lambda_c=0.0, robust=False, robust_order=0,
                   edge="renormalise", slope=None, autocorrelation=True, sampling_lengths=1):
    o = roughness.RoughnessChainOptions()
    if isinstance(form_type, str) and form_type.startswith("poly") and form_type[4:].isdigit():
        o.form.type = roughness.FormType.polynomial  # "poly2", as the CLI's --form
        o.form.degree = int(form_type[4:])
    else:
        o.form.type = roughness.FormType(form_type) if isinstance(form_type, str) else form_type
        o.form.degree = int(degree)
    o.lambda_s = float(lambda_s)
    o.lambda_c = float(lambda_c)
    o.robust = bool(robust)
    o.robust_order = int(robust_order)
    o.edge = roughness.FilterEdge(edge) if isinstance(edge, str) else edge
    o.areal.autocorrelation = bool(autocorrelation)
    o.profile.sampling_lengths = int(sampling_lengths)
    if slope is not None:
        o.areal.slope = roughness.SlopeScheme(slope)
    return o


def roughness_chain(z, dx=1.0, dy=None, *, form="plane", units="m", valid=None, **options):
    """The ISO chain (roughness/roughness_chain.h) on a numpy height map (2-D: z[i, j] at
    x = j·dx, y = i·dy) or profile (1-D), or on a HeightMap / Profile: form removal ("none", "mean",
    "plane", "poly2", "sphere", "cylinder"), λs, λc (lambda_s, lambda_c; length units), the robust
    filter (robust, robust_order), then the parameters (result.parameters.Sa, .Sq, ... or .Ra, ...).
    NaN heights are missing points."""
    o = _chain_options(form, **options)
    if isinstance(z, (roughness.HeightMap, roughness.Profile)):
        surface = z
    else:
        import numpy as np

        a = np.asarray(z)
        if a.ndim == 2:
            surface = roughness.HeightMap(a, dx, dy, 0.0, 0.0, units, valid)
        elif a.ndim == 1:
            surface = roughness.Profile(a, dx, 0.0, units, valid)
        else:
            raise InvalidInputError(f"z: expected a 1-D profile or a 2-D height map, got {a.ndim}-D")
    return roughness.roughness_chain(surface, o)


# ----------------------------------------------------------------------------------------- fidelity


def decimate(mesh, faces=0, max_error=0.0, convex=False, isochoric=False, policy="quadric_volume", hausdorff=True):
    """Quadric edge-collapse simplification to ``faces`` faces and/or a maximum error (fidelity/decimate.h)."""
    o = fidelity.DecimateOptions()
    o.target_faces = int(faces)
    o.max_error = float(max_error)
    o.convex = bool(convex)
    o.isochoric = bool(isochoric)
    o.policy = fidelity.DecimatePolicy(policy) if isinstance(policy, str) else policy
    o.hausdorff = bool(hausdorff)
    return fidelity.decimate(_mesh(mesh), o)


def hausdorff_distance(a, b, relative_error=1e-4):
    """Two-sided Hausdorff distance between two surfaces, with its error bound (fidelity/hausdorff.h)."""
    return fidelity.hausdorff_distance(_mesh(a), _mesh(b), float(relative_error))


def _selection_options(tolerances, dims, roundness, policy, convex, isochoric, hausdorff, max_spheres, neighbours,
                       probe_coarser):
    o = fidelity.SelectionOptions()
    fo = fidelity.FidelityOptions()
    if dims is not None:
        fo.dimension_sources = [d if isinstance(d, form.DimensionSource) else form.dimension_source_from_string(d)
                                for d in dims]
    fo.roundness = bool(roundness)
    fo.decimate.policy = fidelity.DecimatePolicy(policy) if isinstance(policy, str) else policy
    fo.decimate.convex = bool(convex)
    fo.decimate.isochoric = bool(isochoric)
    fo.decimate.hausdorff = bool(hausdorff)
    o.fidelity = fo
    names = fidelity.fidelity_metric_names(fo)
    if isinstance(tolerances, str):
        o.tolerances = fidelity.parse_tolerances(tolerances, names)
    elif isinstance(tolerances, dict):
        o.tolerances = fidelity.parse_tolerances(",".join(f"{k}={v!r}" for k, v in tolerances.items()), names)
    else:
        o.tolerances = list(tolerances)
    o.max_spheres = int(max_spheres)
    o.neighbours = int(neighbours)
    o.probe_coarser = bool(probe_coarser)
    return o


def select_faces(mesh, tolerances, *, dims=None, roundness=False, policy="quadric_volume", convex=False, isochoric=False,
                 hausdorff=True, neighbours=2, probe_coarser=True, original=None):
    """The fewest faces whose descriptor errors stay within ``tolerances`` (fidelity/fidelity_select.h;
    the CLI's ``fidelity --select``): a string as --tol ("volume=0.02,inertia=5%"), a dict
    {"volume": 0.02} or a list of fidelity.Tolerance. dims are dimension source names (default the
    library's: min_volume and ellipsoid_lsq). ``original``: the input's fidelity_metrics when known."""
    o = _selection_options(tolerances, dims, roundness, policy, convex, isochoric, hausdorff, 200, neighbours,
                           probe_coarser)
    return fidelity.select_faces(_mesh(mesh), o, original)


def select_spheres(mesh, method, tolerances, *, max_spheres=200, dims=None, roundness=False, neighbours=2,
                   probe_coarser=True, original=None):
    """The fewest spheres of a clump method ("edt", "favier", "fm", "optimised") within ``tolerances``
    (as select_faces), up to max_spheres."""
    m = clump.ClumpMethod(method) if isinstance(method, str) else method
    o = _selection_options(tolerances, dims, roundness, "quadric_volume", False, False, True, max_spheres, neighbours,
                           probe_coarser)
    return fidelity.select_spheres(_mesh(mesh), m, o, original)


from .interop import from_open3d, from_trimesh, to_open3d, to_trimesh  # noqa: E402

__all__ += ["from_trimesh", "to_trimesh", "from_open3d", "to_open3d"]
