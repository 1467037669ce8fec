#pragma once
/// \file label_surfaces.h
/// One closed surface per label of a labelled image.
///
/// Topology: marching tetrahedra on the voxel-centre lattice with the Freudenthal (Kuhn) split of every
/// cube into six tetrahedra around its (0,0,0)–(1,1,1) diagonal, on the sign pattern of the label's
/// binary indicator (inside / outside, outside beyond the image). The split is the same in every cube, so
/// the surface is a closed 2-manifold whatever the voxel configuration (diagonal contacts included),
/// oriented outward, with one vertex on every lattice edge that joins an inside voxel centre to an
/// outside one. Labels are cropped to their bounding box plus a margin, so memory per label is
/// proportional to its box.
///
/// Geometry (SurfaceMethod): where on its edge each vertex sits.
/// - Smooth (default): at the level of the label's indicator blurred by a Gaussian (automatic_blur_sigma)
///   at which the enclosed volume equals the voxel count's (marching tetrahedra on a smoothed
///   indicator with a volume-preserving level), the crossing on each edge from a cubic through the
///   blurred values along the edge's line, each vertex kept within the middle 96 % of its edge.
///   The sign pattern is kept, so every voxel centre of the label is inside the surface and every other
///   one outside: the surface stays in the band between them, within half a voxel of the voxel boundary
///   along the axes. Where the label touches another label the vertices stay at the edge midpoints, so
///   the two surfaces meet there and never cross. On voxelised ellipsoids of 8 voxels' smallest
///   semi-axis or more the area is within 0.7 % and sphericity within 0.006 (docs/imaging.md,
///   validation/image_surfaces).
/// - ThinPlate: at the zero of a field that is >= 1 at the label's voxel centres and <= -1 at the others
///   and otherwise minimises the discrete thin-plate energy (Lempitsky 2010) in a band around the
///   boundary; same guarantees, measured less accurate and slower than Smooth (kept for comparison).
/// - Staircase: at the edge midpoint: the 0.5 level set of the linearly interpolated binary indicator,
///   vertex = origin + (i, j, k)·voxel_size with half-integer (i, j, k), computed exactly in that form.
///   Flat faces of the voxel set sit half a voxel outside the outer voxel centres, as the voxel faces do
///   (a box of n voxels gets side n·h); but the area is that of the staircase (+22 % on voxelised
///   ellipsoids at any resolution), and curvature and roundness measure its steps.
///
/// Staircase volume bias: convex edges are chamfered (and concave ones filled) by the linear
/// interpolation across the Freudenthal diagonals: a box a×b×c loses about (a+b+c)·h²/4 (the 101³ cube at
/// h = 0.2: mesh volume 8241.804 against 20.2³ = 8242.408, −0.007 %). On smooth convex shapes the bias is
/// negative and shrinks with h/R: sphere of radius R voxels, mesh volume −2.9 % (R = 5), −0.77 % (R = 10),
/// −0.40 % (R = 20), −0.14 % (R = 40); the voxel-count volume of the same images is −1.6 %, −0.47 %,
/// −0.33 %, −0.12 % (centre-in-sphere voxelisation). Per label the voxel-count volume is reported beside
/// the mesh volume.
///
/// Deterministic: the same image gives bit-identical meshes (vertex and face order included), for every
/// method.

#include "grainshape/core/mesh.h"
#include "grainshape/imaging/label_image.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace grainshape::imaging {

/// Where the vertices of a label surface sit on their lattice edges (see the file comment).
enum class SurfaceMethod {
  Smooth,    ///< Gaussian-blurred indicator at the volume-preserving level, constrained; the default
  ThinPlate, ///< thin-plate field constrained by the voxels' signs (Lempitsky 2010)
  Staircase  ///< edge midpoints: the voxels' staircase
};

/// "smooth", "thin_plate", "staircase".
std::string to_string(SurfaceMethod method);
/// Inverse of to_string. \throw InvalidInputError for any other name (the message lists the valid ones).
SurfaceMethod surface_method_from_string(const std::string& name);

/// How the smooth surfaces are computed.
struct SmoothSurfaceOptions {
  SurfaceMethod method = SurfaceMethod::Smooth;
  /// Gaussian sigma in voxels of the finest axis (physically isotropic on anisotropic voxels): the
  /// Smooth method's blur, and the ThinPlate method's starting field. 0 (default): per label,
  /// automatic_blur_sigma of its voxel count.
  double blur_sigma = 0;
  /// ThinPlate: half-width in lattice steps of the band around the voxel boundary where the field is solved.
  int band = 2;
  /// ThinPlate: iteration cap of the constrained solve (accelerated projected gradient).
  int max_iterations = 2000;
  /// ThinPlate: stop when no field value changes by more than this in an iteration (units of the
  /// constraint margin).
  double tolerance = 1e-6;
};

/// The Smooth method's default blur, in voxels of the finest axis: 0.55·sqrt(R) clamped to [1, 2], R the
/// radius in voxels of the sphere of the label's volume. The voxel staircase of a smooth surface of
/// radius R has terraces up to ~sqrt(2R) voxels long (where the surface is nearly parallel to a voxel
/// face), which a blur much narrower than a terrace leaves as ripples that curvature and roundness
/// measure; the shrinkage a blur causes (~sigma²/R) is taken back by the volume-preserving level, and the
/// shape distortion left grows like sigma²/R, so sigma ∝ sqrt(R) keeps both small. The constant and the
/// clamps were chosen on validation/image_surfaces, which charts fixed σ = 1, 1.5, 2, 3 beside this rule.
double automatic_blur_sigma(std::int64_t voxel_count, const Eigen::Vector3d& voxel_size);

/// Labels with fewer voxels than this are under-resolved for surface-derived indices (area,
/// sphericity, curvature, roundness): on validation/image_surfaces the Smooth surface of voxelised
/// ellipsoids misses area 1.5 % or Wadell sphericity 0.01 up to 1,003 voxels (smallest semi-axis 4) and
/// meets both in every case above (equivalent-sphere radius 6.4 voxels and more).
inline constexpr std::int64_t under_resolved_voxels = 1100;

struct LabelSurfaceOptions {
  /// Labels with fewer voxels are skipped (listed in LabelSurfaceResult::skipped_labels).
  std::int64_t min_voxels = 1;
  /// Only these labels (empty = every label other than `background`); labels not in the image are ignored.
  std::vector<std::uint32_t> labels;
  /// The label of the void around particles.
  std::uint32_t background = 0;
  /// Vertex placement (default Smooth) and its parameters.
  SmoothSurfaceOptions surface;
};

/// Voxel statistics of one label.
struct LabelStatistics {
  std::uint32_t label = 0;
  std::int64_t voxel_count = 0;
  std::array<std::int64_t, 3> box_min{0, 0, 0}; ///< smallest voxel index along x, y, z
  std::array<std::int64_t, 3> box_max{0, 0, 0}; ///< largest voxel index (inclusive)
  bool touches_border = false;                  ///< the label has a voxel on the image's outer layer
};

struct LabelSurface {
  LabelStatistics statistics;
  double voxel_volume = 0; ///< voxel_count × sx·sy·sz (length³)
  double mesh_volume = 0;  ///< enclosed volume of `mesh` (length³)
  Mesh mesh;               ///< closed, manifold, outward (see the file comment)
  SurfaceMethod method = SurfaceMethod::Smooth; ///< how `mesh` was placed
  /// voxel_count < under_resolved_voxels: surface-derived indices of this label are unreliable.
  bool under_resolved = false;
};

struct LabelSurfaceResult {
  std::vector<LabelSurface> surfaces;        ///< ascending label order
  std::vector<std::uint32_t> skipped_labels; ///< below min_voxels, ascending
};

/// Every label's voxel count, bounding box and border flag (background excluded), ascending label order.
std::vector<LabelStatistics> label_statistics(const LabelImage& image, std::uint32_t background = 0);

/// The surface of the voxels of `label` inside the index box [box_min, box_max] (inclusive; other voxels
/// count as outside), placed by `surface`. Voxels of labels other than `label` and `background` within one
/// voxel of the box are other grains: the Smooth surface meets theirs at the edge midpoints. Empty mesh
/// when the box holds no such voxel.
/// \throw InvalidInputError when the image's label array does not match its dims, or for invalid
///        `surface` parameters.
Mesh label_surface(const LabelImage& image, std::uint32_t label, const std::array<std::int64_t, 3>& box_min,
                   const std::array<std::int64_t, 3>& box_max, const SmoothSurfaceOptions& surface = {},
                   std::uint32_t background = 0);

/// One surface per label (see LabelSurfaceOptions).
/// \throw InvalidInputError when the image's label array does not match its dims or min_voxels < 1.
LabelSurfaceResult label_surfaces(const LabelImage& image, const LabelSurfaceOptions& options = {});

/// label_surfaces as particles named "label N", with `source` set to `source`.
ParticleSet label_particles(const LabelImage& image, const std::string& source,
                            const LabelSurfaceOptions& options = {});

} // namespace grainshape::imaging
