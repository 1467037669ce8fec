#pragma once
/// \file fidelity_select.h
/// "Model no more than a scene needs": the fewest faces (or spheres per clump method) whose descriptor
/// errors all stay within the user's tolerances. The errors are not monotone in the level, so a bisection
/// is followed by a check of the levels just below the choice (and a new bisection below any that passes).

#include <grainshape/fidelity/fidelity_sweep.h>

#include <limits>
#include <string>
#include <vector>

namespace grainshape {

/// |error| of `metric` must not exceed `max_error`: a relative error for the dimensional metrics
/// (volume=0.02: 2 %), an absolute difference for the dimensionless indices (angelidakis.flatness=0.02:
/// ±0.02), as fidelity_errors defines them.
struct Tolerance {
  std::string metric;
  double max_error = 0;
};

/// Parses "volume=0.02,inertia=0.05,angelidakis.flatness=0.02": comma-separated name=value pairs, the
/// value a fraction or a percentage ("2%"). "inertia" stands for inertia.1, inertia.2 and inertia.3.
/// \throw InvalidInputError for a name not in metric_names (the message lists them), a value that is not
/// a positive number, or an empty spec.
std::vector<Tolerance> parse_tolerances(const std::string& spec, const std::vector<std::string>& metric_names);

/// One evaluated level and whether it meets every tolerance.
struct LevelCheck {
  long target = 0;      ///< requested faces or spheres
  long count = 0;       ///< what the model has
  bool passes = false;
  std::string worst_metric; ///< the metric with the largest |error| / tolerance (or the level's error)
  double worst_ratio = 0;   ///< that ratio (≤ 1 when passing; +inf for a failed or undefined level)
};

/// Checks one level against the tolerances; a level with an error or a NaN in a tolerated metric fails.
LevelCheck check_level(const FidelityLevel& level, const std::vector<Tolerance>& tolerances,
                       const std::vector<std::string>& metric_names);

struct SelectionOptions {
  std::vector<Tolerance> tolerances; ///< at least one
  long min_faces = 4;     ///< smallest face count tried (a tetrahedron has 4)
  int min_spheres = 1;
  int max_spheres = 200;  ///< largest sphere count tried; no clump passes → found = false
  /// Levels just below the bisection's choice that are evaluated too (each that passes restarts the
  /// bisection below it): guards against the non-monotone errors.
  int neighbours = 2;
  /// Also probe the coarser levels choice/2, choice/4, … (down to the minimum); one that passes
  /// restarts the search below it. Catches a coarse level that passes below a failing band.
  bool probe_coarser = true;
  FidelityOptions fidelity;
};

struct Selection {
  bool found = false;   ///< a level within the tolerances exists in the searched range
  long target = 0;      ///< its requested count (faces: the original's when nothing coarser passes)
  FidelityLevel level;  ///< the chosen model (for faces: the original itself when no decimation passes)
  std::vector<LevelCheck> evaluations; ///< every level evaluated, ascending count
  /// A level above the choice fails (errors are not monotone there): the choice passes, but a
  /// neighbouring, finer model would not — worth a look.
  bool non_monotone = false;
};

/// Fewest faces (even counts from min_faces up to the original's) within the tolerances. `original`: the
/// mesh's fidelity_metrics for options.fidelity when already computed (e.g. by fidelity_sweep), else null.
/// \throw InvalidInputError without tolerances; as fidelity_metrics when the original cannot be characterised.
Selection select_faces(const Mesh& mesh, const SelectionOptions& options, const std::vector<double>* original = nullptr);

/// Fewest spheres of `method` within the tolerances; `original` as for select_faces.
Selection select_spheres(const Mesh& mesh, ClumpMethod method, const SelectionOptions& options,
                         const std::vector<double>* original = nullptr);

/// The DEM cost of modelling each particle with its own selected level instead of one fixed level for
/// all: the number of faces (or spheres) a scene of the selected particles holds — the cost driver of
/// polyhedral contact detection and of multi-sphere contacts alike (Angelidakis 2021, §3.3).
struct SelectionCost {
  long particles = 0;      ///< particles with a selected model (Selection::found)
  long selected_total = 0; ///< sum of their selected counts
  long fixed_level = 0;    ///< the baseline count per particle
  long fixed_total = 0;    ///< fixed_level × particles
  /// 1 − selected_total / fixed_total: the fraction of faces (spheres) saved; NaN when fixed_level or
  /// particles is 0. Negative when the selection needs more than the baseline.
  double saved = std::numeric_limits<double>::quiet_NaN();
  /// The largest selected count: the cheapest single level the search found sufficient for every
  /// particle (uniform_total = uniform_level × particles).
  long uniform_level = 0;
  long uniform_total = 0;
};

/// The cost of the selected counts (Selection::level.count of each found selection) against
/// `fixed_level`. 	hrow InvalidInputError for a negative count or fixed_level.
SelectionCost selection_cost(const std::vector<long>& selected_counts, long fixed_level);

} // namespace grainshape
