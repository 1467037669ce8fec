#pragma once
/// \file shape_distribution.h
/// Shape distributions on the elongation–flatness–compactness ternary diagram of Angelidakis, Nadimi &
/// Utili 2022 \cite Angelidakis2022, their distances (total variation and the earth mover's distance,
/// Rubner, Tomasi & Guibas 2000 \cite Rubner2000), and the selection of simplified particles whose bin
/// frequencies match those of the originals (Angelidakis 2021, ch. 6 \cite Angelidakis2021).
///
/// Ternary grid. The indices F (flatness), E (elongation) and C (compactness) of angelidakis() are
/// non-negative and sum to 1, so a particle is a point of an equilateral triangle. It is drawn with side 1,
/// vertex F = 1 at (0, 0), vertex E = 1 at (1, 0) and vertex C = 1 at (1/2, √3/2):
/// x = E + C/2, y = (√3/2) C (ternary_point). Every distance below is Euclidean in this plane; any other
/// assignment of the vertices gives the same distances. With n bins per side the lines F, E, C = i/n
/// (i = 1 … n−1) cut the triangle into n² congruent triangular cells of side 1/n.
///
/// Cell numbering. Row k = 0 … n−1 holds the cells with k/n ≤ C ≤ (k+1)/n, numbered from the F–E edge
/// (bottom) up; row k has 2(n−k)−1 cells and starts at index k(2n−k). Inside a row the cells are numbered
/// by increasing x (from the F side to the E side), alternating "up" cells (apex towards C = 1) and "down"
/// cells: position 2j is the up cell with j/n ≤ E, position 2j+1 the down cell right of it. In barycentric
/// lattice terms an up cell (i, j, k), i + j + k = n − 1, is {F ≥ i/n, E ≥ j/n, C ≥ k/n}, a down cell
/// (i, j, k), i + j + k = n − 2, is {F ≤ (i+1)/n, E ≤ (j+1)/n, C ≤ (k+1)/n}. For n = 1 the only cell is 0.
///
/// Tie rule (points on cell edges). Cells are half-open: a point exactly on a grid line C = k/n belongs to
/// the row above it (larger C), on a line E = j/n to the cell with the larger E, on a line F = i/n to the
/// cell with the larger F. Where the larger side lies outside the triangle (its edges) the point goes to
/// the cell inside. A lattice node (n·F, n·E, n·C all integers) goes to the up cell of which it is the
/// F corner (bottom-left corner) when F > 0, to the up cell of which it is the E corner (bottom-right)
/// when F = 0, and vertex C = 1 to the top cell n² − 1; so vertex F = 1 is in cell 0, vertex E = 1 in
/// cell 2n − 2. The comparisons use n·F, n·E, n·C as
/// computed in double precision: values within rounding of a line may fall on either side of it.
///
/// Size classes (optional). Given ascending sieve limits d₁ < … < d_m, a particle of size s is in class
/// q = number of limits ≤ s: class 0 passes the finest sieve (s < d₁), class q is retained on sieve d_q
/// and passes d_{q+1} (d_q ≤ s < d_{q+1}), class m is retained on the coarsest (s ≥ d_m). The sieve size of a
/// particle is conventionally its intermediate dimension I (shape_point sets size = I), which is what
/// decides whether a particle of dimensions S ≤ I ≤ L passes a square mesh. Bins are then (class, cell)
/// pairs, numbered class·n² + cell.

#include <grainshape/form/form_indices.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace grainshape {

/// One particle's position in the ternary diagram (dimensionless, F + E + C = 1) and its sieve size
/// (length units; used only with sieve limits).
struct ShapePoint {
  double flatness = 0;    ///< F, Angelidakis et al. 2022
  double elongation = 0;  ///< E
  double compactness = 0; ///< C
  double size = 0;        ///< sieve size, conventionally the intermediate dimension I
};

/// The Angelidakis et al. 2022 \cite Angelidakis2022 indices of dimensions S ≤ I ≤ L (angelidakis()), with
/// size = I (the sieve-size convention). \throw InvalidInputError as check_form_dimensions.
ShapePoint shape_point(const FormDimensions& d);

/// How particles are binned: n bins per side of the ternary diagram, optionally per sieve size class.
struct ShapeBinning {
  int bins_per_side = 5;            ///< n ≥ 1 (at most 100); n² cells
  std::vector<double> sieve_limits; ///< strictly ascending, positive, finite (length units); empty: no classes
};

/// Cartesian position of (F, E, C) in the side-1 equilateral embedding: (E + C/2, (√3/2) C).
Eigen::Vector2d ternary_point(double flatness, double elongation, double compactness);

/// Index (0 … n²−1) of the ternary cell holding (F, E, C); numbering and tie rule in the file comment.
/// Values in [−1e-9, 0) are treated as 0.
/// \throw InvalidInputError when n < 1 or n > 100, a value is not finite or outside [−1e-9, 1 + 1e-9],
///        or |F + E + C − 1| > 1e-9.
int ternary_bin(double flatness, double elongation, double compactness, int bins_per_side);

/// Centroids of the n² cells as (F, E, C) (row i = cell i). An up cell (i, j, k) has its centroid at
/// (i + 1/3, j + 1/3, k + 1/3)/n, a down cell at (i + 2/3, j + 2/3, k + 2/3)/n.
/// \throw InvalidInputError when n < 1 or n > 100.
Eigen::MatrixX3d ternary_cell_centres(int bins_per_side);

/// Euclidean distance between the centroids of cells a and b in the side-1 embedding. Two cells sharing
/// an edge are 1/(n√3) apart. \throw InvalidInputError for a bad n or cell index.
double ternary_cell_distance(int a, int b, int bins_per_side);

/// Size class of a sieve size: the number of limits ≤ size (see the file comment); 0 without limits.
/// \throw InvalidInputError when the limits are not strictly ascending, positive and finite, or, with
///        limits, when size is not finite.
int size_class(double size, const std::vector<double>& sieve_limits);

/// Number of bins of a binning: (sieve_limits.size() + 1) · n².
int bin_count(const ShapeBinning& binning);

/// Bin (class · n² + cell) of one particle. \throw InvalidInputError as ternary_bin and size_class.
int shape_bin(const ShapePoint& p, const ShapeBinning& binning);

/// Particle counts per bin (length bin_count(binning)); they sum to points.size().
/// \throw InvalidInputError as shape_bin; the message names the particle's index.
std::vector<std::int64_t> shape_histogram(const std::vector<ShapePoint>& points, const ShapeBinning& binning);

/// Distances between two distributions given as counts per bin (each normalised by its own total).
struct DistributionDistance {
  /// ½ Σ |p_b − q_b| over the bins (size class × cell); in [0, 1].
  double total_variation = 0;
  /// The same over the ternary cells with the size classes pooled (equal to total_variation without classes).
  double total_variation_shape = 0;
  /// Earth mover's distance (Rubner et al. 2000) between the pooled ternary distributions, ground distance
  /// = distance between cell centroids in the side-1 triangle (dimensionless, ≤ 1): the least mean distance
  /// the particles of one distribution must travel in the diagram to take the shape of the other.
  double earth_movers = 0;
};

/// Earth mover's distance \cite Rubner2000 between two histograms over the n² ternary cells (counts, each
/// normalised by its total), ground distance ternary_cell_distance. Solved exactly: the counts are scaled
/// to the common total Σp·Σq (integers), the mass common to a cell stays in place (optimal for a metric
/// ground distance), and the rest is a transportation problem on the complete bipartite graph surplus
/// cells → deficit cells, solved by LEMON's primal network simplex (Ahuja, Magnanti & Orlin 1993
/// \cite Ahuja1993; Dezső, Jüttner & Kovács 2011 \cite Dezso2011) on the costs rounded to multiples of
/// 2^-k, k ≥ 44 (optimal for the true costs to 2^-k), the work then summed with the true costs. Dense
/// random histograms take 0.15 ms at n = 10, 10 ms at n = 20, 60 ms at n = 30, 0.5 s at n = 50 and 10 s
/// (1.9 GB) at n = 100; a histogram of a few hundred particles takes milliseconds at any n.
/// \throw InvalidInputError when the lengths are not n², a count is negative, or a histogram is empty;
///        SolverError if the network simplex reports no optimum (not expected: the problem is balanced).
double ternary_emd(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& q, int bins_per_side);

/// Total variation (joint and pooled) and ternary EMD of two histograms of the same binning.
/// \throw InvalidInputError as ternary_emd, or when the lengths are not bin_count(binning).
DistributionDistance distribution_distance(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& q,
                                           const ShapeBinning& binning);

struct MatchOptions {
  ShapeBinning binning;  ///< 5 bins per side, no size classes
  /// Particles to select, M ≥ 1; 0 = as many as there are originals.
  long sample_size = 0;
  /// true (default): a candidate may be selected more than once, as a DEM sample larger than the
  /// scanned set needs, and an exact match is possible whenever every needed bin has a candidate (or a
  /// substitute). Reuse is balanced: inside a bin every candidate is used ⌊t/c⌋ or ⌈t/c⌉ times (t drawn
  /// from c candidates), and the extra uses go to a seeded random choice — never i.i.d. draws, which would
  /// repeat particles needlessly. false: each candidate at most once (M ≤ candidates); bins short of
  /// candidates are then filled from the spare candidates of other bins by a minimum-cost transport (the
  /// least total centroid distance), the generalisation of "nearest bin" to limited stock.
  bool replacement = true;
  /// Seed of the order of equal remainders and of the choice of candidates inside a bin (mt19937_64 with
  /// our own Fisher–Yates shuffle, so the selection is the same with any standard library).
  std::uint64_t seed = 1;
};

/// A needed bin that had no (or, without replacement, too few) candidates, filled from another bin.
struct BinSubstitution {
  int target_bin = 0; ///< bin that needed particles
  int source_bin = 0; ///< bin the particles were taken from
  long count = 0;     ///< particles taken
  double distance = 0; ///< ternary centroid distance between the two cells
};

struct MatchResult {
  int bins_per_side = 5;
  int size_classes = 1;
  /// Selected candidate indices, ascending; with replacement an index appears once per use.
  std::vector<long> selection;
  /// Per bin (length size_classes · n², numbered class · n² + cell).
  std::vector<std::int64_t> original_counts;  ///< the originals' histogram
  std::vector<std::int64_t> candidate_counts; ///< the histogram of all candidates
  std::vector<std::int64_t> target_counts;    ///< M · original share, largest-remainder rounded (sums to M)
  std::vector<std::int64_t> selected_counts;  ///< the histogram of the selection (candidates' own bins)
  std::vector<BinSubstitution> substitutions; ///< in order of target bin, then source bin
  DistributionDistance before; ///< originals vs all candidates
  /// originals vs the target counts: the rounding's share (0 when every M·N_b/N is an integer). Its
  /// total variation is the least any selection of M particles can reach (largest remainder minimises it).
  DistributionDistance target;
  DistributionDistance after;  ///< originals vs the selection
};

/// Select M simplified particles whose bin frequencies match those of the originals (Angelidakis 2021,
/// ch. 6 \cite Angelidakis2021; indices of Angelidakis et al. 2022 \cite Angelidakis2022).
///
/// The target count of bin b is M·N_b/N (N_b originals of N in b), rounded by largest remainder so the
/// targets sum to M exactly (equal remainders in a seeded random order). Each bin draws its target from its own
/// candidates; a bin that needs particles but has no candidate takes them from the nearest bin that has
/// candidates — smallest size-class difference first, then smallest centroid distance, then lowest bin
/// index (exact integer comparison of squared distances, so equal distances tie deterministically).
/// Without replacement, shortfalls are moved from bins with spare candidates by a min-cost transport whose
/// cost is the centroid distance plus 2 per size class crossed (more than any move inside the diagram, so
/// moves inside a class are preferred).
/// Deterministic for a given seed.
///
/// \param originals shapes of the original particles; \param candidates shapes of their simplified
///        versions at one fidelity level (normally the same particles, same order; simplification can
///        move a particle to another bin). Indices in the result refer to `candidates`.
/// \param options binning, sample size M, replacement and seed (MatchOptions).
/// \throw InvalidInputError when originals or candidates is empty, a point is invalid (as shape_bin; the
///        message names the list and index), M < 0, or without replacement M > candidates.size().
MatchResult match_distribution(const std::vector<ShapePoint>& originals, const std::vector<ShapePoint>& candidates,
                               const MatchOptions& options = {});

} // namespace grainshape
