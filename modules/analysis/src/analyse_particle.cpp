#include "grainshape/analysis/analyse_particle.h"

#include <grainshape/core/exceptions.h>
#include <grainshape/core/remove_unreferenced.h>
#include <grainshape/core/transforms.h>

#include <exception>
#include <utility>

namespace grainshape {

namespace {

/// Curvature, roundness and angularity of `mesh` (outward, or the vertices' surface when the form is
/// from_vertices), measured against the form's inscribed sphere and, for Harkness–Zervos, its ellipsoid.
RoundnessAnalysis analyse_roundness(const Mesh& mesh, const FormReport& form, const RoundnessAnalysisOptions& o,
                                    const CharacteriseOptions& form_options) {
  RoundnessAnalysis r;
  try {
    r.curvature.value = compute_curvature(mesh, o.curvature);
    r.summary = summarise(*r.curvature.value);
  } catch (const std::exception& e) {
    r.curvature.error = e.what();
    return r;
  }
  const Curvature& curvature = *r.curvature.value;
  // Wadell and Wentworth roundness, the corners and the Kong–Fonseca angularity are measured against the
  // maximal inscribed sphere (Wadell 1932; Angelidakis 2021, ch. 2): characterise's, never a second
  // computation of it, and they are skipped without it.
  if (form.from_vertices)
    r.skipped = "roundness and angularity need the inscribed sphere and the enclosed solid; " +
                (form.skipped.empty() ? std::string("the surface bounds no solid") : form.skipped.front().reason);
  else if (!form.inscribed_sphere)
    r.skipped = "Wadell and Wentworth roundness, the corners and the Kong-Fonseca angularity are measured against "
                "the maximal inscribed sphere, which --no-inscribed-sphere skipped";
  if (r.skipped.empty()) {
    r.roundness.emplace();
    if (!form.inscribed_sphere->ok()) {
      r.roundness->error = "the maximal inscribed sphere failed: " + form.inscribed_sphere->error;
    } else {
      try {
        RoundnessOptions ro = o.roundness;
        ro.inscribed_radius = form.inscribed_sphere->value->sphere.radius;
        Roundness round = roundness(mesh, curvature, ro);
        r.angularity_kong_fonseca = kong_fonseca_angularity(mesh, curvature, round.inscribed_radius, ro.corner_tolerance);
        r.roundness->value = std::move(round);
      } catch (const std::exception& e) {
        r.roundness->error = e.what();
      }
    }
  }
  if (form.from_vertices) return r; // the ellipsoid overlap is a volume: it needs the solid
  r.harkness_zervos.emplace();
  try {
    HarknessZervosOptions ho = o.angularity;
    ho.fitted.reset();
    // characterise's ellipsoid is the one fit_ellipsoid(mesh, ho.ellipsoid) would give when the method
    // and the mvee settings agree (the only settings of the fit).
    const EllipsoidResult* e = form.find(ho.ellipsoid.method);
    if (e && e->ok() && form_options.ellipsoid.mvee_tolerance == ho.ellipsoid.mvee_tolerance &&
        form_options.ellipsoid.max_iterations == ho.ellipsoid.max_iterations)
      ho.fitted = *e->value;
    r.harkness_zervos->value = harkness_zervos_angularity(mesh, ho);
  } catch (const std::exception& e) {
    r.harkness_zervos->error = e.what();
  }
  return r;
}

} // namespace

std::string ParticleAnalysis::label() const { return name.empty() ? source : source + " [" + name + "]"; }

ParticleAnalysis analyse_particle(const Particle& p, const ParticleAnalysisOptions& options) {
  ParticleAnalysis a;
  a.source = p.source;
  a.name = p.name;
  try {
    a.check = check_mesh(p.mesh, options.check);
    const MeshCheck& check = *a.check;
    // Vertices in no face are counted (isolated_vertices) but are not part of the solid: a stray one
    // would enter the hull, the boxes and the volume's rounding threshold.
    Mesh surface_only;
    if (check.isolated_vertices > 0) {
      surface_only = p.mesh;
      remove_unreferenced(surface_only);
    }
    const Mesh& solid = check.isolated_vertices > 0 ? surface_only : p.mesh;
    const bool strict = options.strict;
    // A closed, consistently oriented surface wound inward still bounds one solid: that of its reversal
    // (docs/form.md, "Surfaces that bound no solid as given").
    const bool inward = check.is_integrable() && check.signed_volume < 0;
    if (options.form && check.finite && check.indices_valid && (check.outward || !strict)) {
      CharacteriseOptions co = *options.form;
      co.mass = options.mass;
      co.reorient_inward = co.from_vertices = true;
      // The check is shared when it is of the same vertices (characterise's own would see no isolated ones).
      auto run = [&] { return check.isolated_vertices > 0 ? characterise(solid, co) : characterise(solid, check, co); };
      std::optional<FormReport> form;
      if (check.is_integrable()) {
        form = run(); // a solid: its errors are the particle's
      } else {
        try {
          form = run();
        } catch (const std::exception& e) {
          // Too few or coplanar vertices: nothing is defined, which is not an error of the particle.
          a.form_error = e.what();
        }
      }
      if (form) {
        a.hull = form->hull;
        if (!form->from_vertices) {
          a.reoriented = form->reoriented;
          a.mass = form->mass;
        }
        // Curvature and roughness need the outward normals, so they see the reversed faces too.
        const Mesh reversed = form->reoriented ? with_faces_reversed(solid) : Mesh{};
        const Mesh& oriented = form->reoriented ? reversed : solid;
        a.form = std::move(form);
        if (options.roundness.enabled) a.roundness = analyse_roundness(oriented, *a.form, options.roundness, co);
        if (options.roughness && !a.form->from_vertices) {
          a.roughness.emplace();
          try {
            a.roughness->value = roughness::particle_roughness(oriented, *options.roughness);
          } catch (const std::exception& e) {
            a.roughness->error = e.what();
          }
        }
        if (options.keep_surface) a.surface = oriented;
      }
    } else if (check.is_integrable()) {
      const bool reorient = inward && !strict;
      a.mass = mass_properties(reorient ? with_faces_reversed(solid) : solid, options.mass);
      a.reoriented = reorient;
      a.hull = convex_hull(solid);
      if (options.keep_surface) a.surface = reorient ? with_faces_reversed(solid) : solid;
    }
  } catch (const std::exception& e) {
    a.error = e.what();
  }
  return a;
}

std::vector<ParticleAnalysis> analyse_repaired(const Particle& p, const ParticleAnalysisOptions& options,
                                               const RepairOptions& repair_options) {
  RepairResult repaired;
  try {
    repaired = repair(p.mesh, repair_options);
    if (repaired.meshes.empty())
      throw TopologyError("repair left no component (" + std::to_string(repaired.report.dropped_components) +
                          " dropped as debris)");
  } catch (const std::exception& e) {
    // What the unrepaired particle looks like, so that the error can be understood.
    ParticleAnalysis a;
    a.source = p.source;
    a.name = p.name;
    a.error = e.what();
    try {
      a.check = check_mesh(p.mesh, options.check);
    } catch (const std::exception&) {
      // the repair's message says what is wrong
    }
    if (!repaired.report.log.empty() || repaired.report.components > 0) a.repair = repaired.report;
    return {std::move(a)};
  }
  std::vector<ParticleAnalysis> out;
  const std::size_t n = repaired.meshes.size();
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Particle component{p.source, p.name, std::move(repaired.meshes[k])};
    if (n > 1) component.name = (p.name.empty() ? "" : p.name + " ") + "component " + std::to_string(k + 1);
    out.push_back(analyse_particle(component, options));
    out.back().repair = repaired.report;
  }
  return out;
}

} // namespace grainshape
