#pragma once
/// \file height_map.h
/// Height maps (areal, ISO 25178-2 "scale-limited surface" on a regular grid) and profiles (ISO 21920-2 /
/// ISO 4287), each with its sampling steps, units and a validity mask for missing points.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace grainshape::roughness {

/// What an instrument file says about where the data came from. Every field is empty when the file does
/// not carry it; readers copy text as the file writes it (trimmed), dates too (Digital Surf's numeric date
/// fields become ISO 8601).
struct SurfaceMetadata {
  std::string format;     ///< file format read, e.g. "Alicona AL3D" (set by every reader)
  std::string vendor;     ///< instrument maker, e.g. "Bruker", "Sensofar"
  std::string instrument; ///< instrument model or name, e.g. "Dimension V"
  std::string software;   ///< writing software and version
  std::string date;       ///< acquisition date and time
  std::string channel;    ///< name of the channel read (AFM: "Height", "Phase"; "" if the file has one unnamed)
  int channel_index = 0;  ///< its index among `channels`
  std::vector<std::string> channels; ///< names of every channel of the file, in file order
  std::string comment;               ///< free text of the file (title, description, objective)
  /// Unit of z when the channel is not a height (an AFM phase in "deg", an amplitude in "V"): z is then in this
  /// unit and only dx, dy use `units`. Empty for heights (z in `units`).
  std::string value_unit;
};

/// Heights, one row per y position and one column per x position (row-major, x fastest, as X3P stores them).
using HeightGrid = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// true where a point was measured; the same shape as the heights.
using ValidityMask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// z(i, j) measured at x = x0 + j·dx, y = y0 + i·dy. Lateral and vertical values are in one length unit
/// (`units`, e.g. "m"); readers convert when the file stores heights in another unit.
struct HeightMap {
  HeightGrid z;             ///< heights; the value at an invalid point is unspecified (readers put NaN)
  ValidityMask valid;       ///< empty = every point valid; otherwise the shape of z
  double dx = 1.0;          ///< step between columns (length units), > 0
  double dy = 1.0;          ///< step between rows (length units), > 0
  double x0 = 0.0;          ///< x of column 0
  double y0 = 0.0;          ///< y of row 0
  std::string units = "m";  ///< length unit of dx, dy and z ("" = unknown)
  SurfaceMetadata metadata; ///< where the map came from (readers fill what the file carries)

  [[nodiscard]] Eigen::Index rows() const { return z.rows(); }
  [[nodiscard]] Eigen::Index cols() const { return z.cols(); }
  [[nodiscard]] bool has_mask() const { return valid.size() > 0; }
  [[nodiscard]] bool is_valid(Eigen::Index i, Eigen::Index j) const { return !has_mask() || valid(i, j); }
};

/// z_k measured at x = x0 + k·dx.
struct Profile {
  Eigen::VectorXd z;        ///< heights; the value at an invalid point is unspecified
  Eigen::Array<bool, Eigen::Dynamic, 1> valid; ///< empty = every point valid
  double dx = 1.0;          ///< sampling step (length units), > 0
  double x0 = 0.0;
  std::string units = "m";
  /// Positions as the file recorded them (e.g. rounded to the printed decimals), used only by
  /// ProfileOptions::piecewise_linear; empty = x0 + k·dx. Same size as z otherwise.
  Eigen::VectorXd x;
  SurfaceMetadata metadata; ///< where the profile came from

  [[nodiscard]] Eigen::Index size() const { return z.size(); }
  [[nodiscard]] bool has_mask() const { return valid.size() > 0; }
  [[nodiscard]] bool is_valid(Eigen::Index k) const { return !has_mask() || valid(k); }
};

/// Number of valid points.
[[nodiscard]] Eigen::Index valid_count(const HeightMap& map);
[[nodiscard]] Eigen::Index valid_count(const Profile& profile);

/// Checks the invariants above: non-empty, positive finite steps, mask shape, every valid height finite.
/// \throw InvalidInputError naming `what` and the first offending point.
void validate(const HeightMap& map, const std::string& what = "height map");
void validate(const Profile& profile, const std::string& what = "profile");

/// The same surface rotated by +90° about z (x' = −y, y' = x): rows become columns. For invariance tests.
[[nodiscard]] HeightMap rotated_90(const HeightMap& map);

/// Row `i` of a map as a profile along x.
[[nodiscard]] Profile row_profile(const HeightMap& map, Eigen::Index i);

/// Factor that converts a length in `unit` to metres ("m", "mm", "um"/"µm", "nm", "pm", "in", "mil"); 0 if unknown.
/// Any SI prefix (f p n µ m c d k) before "m" is understood, with µ written as "u", "µ" (UTF-8 or Latin-1),
/// Greek mu or MS-DOS code page 437's 0xE6; also "Å"/"A" and "micron".
[[nodiscard]] double metres_per_unit(const std::string& unit);

/// The canonical spelling of a length unit ("µm" for every way of writing micrometres, "m", "nm", ...);
/// `unit` unchanged when it is not a known length unit.
[[nodiscard]] std::string canonical_length_unit(const std::string& unit);

} // namespace grainshape::roughness
