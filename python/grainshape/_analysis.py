"""grainshape.analyse: the per-particle pipeline with keyword options (docs/python.md, "analyse").

The options map one to one onto analysis/analyse_particle.h's ParticleAnalysisOptions and onto the
flags of ``grainshape characterise`` (docs/cli.md), so that ``analyse(p, **o).to_dict()`` is the particle
entry the CLI writes with the same flags.
"""

import json

from ._grainshape import InvalidInputError
from ._grainshape import analysis as _analysis
from ._grainshape import core as _core
from ._grainshape import form as _form
from ._grainshape import roughness as _roughness
from ._grainshape import roundness as _roundness

_ALL_BOXES = ["aabb", "pca", "inertia", "cgal", "min_volume", "min_area", "min_edge_sum"]
_ALL_ELLIPSOIDS = ["lsq", "inertia", "mvee"]


def _names(value, what, all_names):
    """A list of method names from a name, a list of names, or "all" (as the CLI's --obb all)."""
    if value is None:
        return []
    if isinstance(value, str):
        value = [value]
    out = []
    for v in value:
        if v == "all":
            out.extend(all_names)
        else:
            if not isinstance(v, str) and not hasattr(v, "name"):
                raise TypeError(f"{what}: expected method names, got {v!r}")
            out.append(v)
    return out


def _enum(enum_type, value, what):
    """An enum value from its name, with the names listed when it is unknown."""
    if isinstance(value, enum_type):
        return value
    if not isinstance(value, str):
        raise TypeError(f"{what}: expected a name (str), got {type(value).__name__}")
    try:
        return enum_type(value)
    except InvalidInputError as e:
        raise InvalidInputError(f"{what}: {e}") from None


def analysis_options(
    *,
    form=True,
    self_intersections=True,
    density=1.0,
    exact=False,
    strict=False,
    dims=("min_volume",),
    obb=(),
    ellipsoids=(),
    bounding_sphere=True,
    inscribed_sphere=True,
    orientation_tensor=True,
    obb_work_budget=1_000_000,
    obb_tolerance=1e-9,
    roundness=True,
    curvature="jet",
    angularity_ellipsoid="inertia",
    roughness_patch=None,
    roughness_cutoff=None,
    keep_surface=False,
):
    """ParticleAnalysisOptions from keywords (defaults: the C++ ones, which the CLI's are too).

    form: characterise the form (False = checks, mass properties and hull only, as ``grainshape info``).
    dims: dimension sources of the form indices ("min_volume", "aabb", "lsq", "ellipsoid_inertia", ...).
    obb, ellipsoids: extra boxes / ellipsoids beyond those ``dims`` needs, or "all" (``--obb``, ``--ellipsoid``).
    curvature: "jet" or "meyer"; angularity_ellipsoid: "inertia", "lsq" or "mvee".
    roughness_patch: patch radius of the particle roughness (None = none); roughness_cutoff: its
    lambda_c (default: the patch radius), as ``--roughness-patch`` / ``--roughness-lc``.
    """
    o = _analysis.ParticleAnalysisOptions()
    o.check.self_intersections = bool(self_intersections)
    o.mass.arithmetic = _core.Arithmetic.exact if exact else _core.Arithmetic.double
    o.mass.density = float(density)
    o.strict = bool(strict)
    o.keep_surface = bool(keep_surface)
    if form:
        co = _form.CharacteriseOptions()
        co.obb_methods = [_enum(_form.ObbMethod, m, "obb") for m in _names(obb, "obb", _ALL_BOXES)]
        co.ellipsoid_methods = [
            _enum(_form.EllipsoidMethod, m, "ellipsoids") for m in _names(ellipsoids, "ellipsoids", _ALL_ELLIPSOIDS)
        ]
        if isinstance(dims, str):
            dims = [dims]
        co.dimension_sources = [
            d if isinstance(d, _form.DimensionSource) else _form.dimension_source_from_string(d) for d in dims
        ]
        co.bounding_sphere = bool(bounding_sphere)
        co.inscribed_sphere = bool(inscribed_sphere)
        co.orientation_tensor = bool(orientation_tensor)
        co.obb.work_budget = int(obb_work_budget)
        co.obb.relative_tolerance = float(obb_tolerance)
        o.form = co
    o.roundness.enabled = bool(form and roundness)
    if o.roundness.enabled:
        o.roundness.curvature.estimator = _enum(_roundness.CurvatureEstimator, curvature, "curvature")
        o.roundness.angularity.ellipsoid.method = _enum(_form.EllipsoidMethod, angularity_ellipsoid, "angularity_ellipsoid")
    if roughness_patch is not None:
        ro = _roughness.ParticleRoughnessOptions()
        ro.patch_radius = float(roughness_patch)
        ro.cutoff = float(roughness_cutoff) if roughness_cutoff else float(roughness_patch)
        o.roughness = ro
    return o


class Analysis:
    """One particle's analysis: the attributes of analysis/analyse_particle.h's ParticleAnalysis
    (check, mass, hull, form, roundness, roughness, error, ok, label, ...) and ``to_dict()``, the JSON
    object ``grainshape characterise`` writes for it (docs/cli.md)."""

    __slots__ = ("result", "options")

    def __init__(self, result, options):
        self.result = result  # the bound C++ ParticleAnalysis
        self.options = options  # the ParticleAnalysisOptions it ran with

    def __getattr__(self, name):
        return getattr(self.result, name)

    def __dir__(self):
        return sorted(set(dir(type(self))) | {n for n in dir(self.result) if not n.startswith("_")})

    def to_json(self):
        """The particle's JSON object as a compact string (analysis/particle_json.h)."""
        return _analysis.particle_json(self.result, self.options)

    def to_dict(self):
        """The particle's JSON object as a dict (the CLI's particle entry, without the input's info key)."""
        return json.loads(self.to_json())

    def __repr__(self):
        state = "ok" if self.result.ok else "error: " + self.result.error
        return f"<grainshape.Analysis {self.result.label} ({state})>"


def as_particle(obj):
    """A Particle from a Particle, a Mesh or a (V, F) pair."""
    if isinstance(obj, _core.Particle):
        return obj
    if isinstance(obj, _core.Mesh):
        return _core.Particle(obj)
    if isinstance(obj, tuple) and len(obj) == 2:
        return _core.Particle(_core.Mesh(*obj))
    raise TypeError(f"expected a grainshape.Particle, Mesh or (V, F) pair, got {type(obj).__name__}")


def analyse(particle, *, repair=False, options=None, **keywords):
    """Analyse one particle (analysis/analyse_particle.h): checks, mass properties, hull, form,
    curvature, roundness, angularity, optional roughness. Keywords as analysis_options(); or pass a
    ready ParticleAnalysisOptions as ``options``. A particle's own problems do not raise: they are in
    ``.error`` (``.ok`` False). With ``repair=True`` the particle is repaired first and a list of
    Analysis is returned, one per component (analyse_repaired). Runs without the GIL."""
    if options is not None and keywords:
        raise TypeError("analyse: pass either options= or keywords, not both")
    o = options if options is not None else analysis_options(**keywords)
    p = as_particle(particle)
    if repair:
        return [Analysis(r, o) for r in _analysis.analyse_repaired(p, o)]
    return Analysis(_analysis.analyse_particle(p, o), o)
