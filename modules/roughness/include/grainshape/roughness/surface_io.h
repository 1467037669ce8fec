#pragma once
/// \file surface_io.h
/// One entry point for every height-data format: the format is detected from the file's content (magic bytes,
/// header keys) and, for the formats without a signature, from its extension. docs/roughness.md, "Readers and
/// writers", lists the formats, the instruments that write them and the metadata kept.

#include "grainshape/roughness/height_map.h"

#include <string>
#include <variant>
#include <vector>

namespace grainshape::roughness {

using Surface = std::variant<HeightMap, Profile>;

struct SurfaceReadOptions {
  /// Channel of a multi-channel file (AFM height, phase, ...): a name (case-insensitive, the first of equal
  /// names) or a decimal index; empty = the file's first channel.
  std::string channel;
  /// Plain text matrices (csv, txt, asc without a Gwyddion header): the column step, when the file gives none
  /// in a '# dx=' line (a step in the file wins); 0 = the file's. Ignored by formats that store their steps.
  double dx = 0;
  double dy = 0;     ///< row step for text matrices; 0 = the file's, else dx
  std::string units; ///< length unit of dx, dy and z for text matrices; empty = the file's
};

/// Reads `path` in the format detect_surface_format finds; see the format's reader for what it reads.
/// \throw IOError starting with the path: unknown or unsupported formats (with the reason) and everything the
///        readers reject (truncated, corrupt, unsupported variants, a channel that does not exist).
[[nodiscard]] Surface read_surface(const std::string& path, const SurfaceReadOptions& options = {});

/// Short name of the file's format ("x3p", "al3d", "nanoscope", ... as in surface_formats()), from its first
/// bytes or, for formats without a signature (Sensofar PLU, NanoFocus NMS, text), its extension; "" if unknown.
/// Formats recognised but not read (MNT, DATX, VK4, LEXT) have their own names too.
/// \throw IOError when the file cannot be opened.
[[nodiscard]] std::string detect_surface_format(const std::string& path);

/// Names of the channels in the file (one, possibly empty, for single-channel formats).
/// \throw IOError as read_surface.
[[nodiscard]] std::vector<std::string> surface_channels(const std::string& path);

/// One file format, for listings (`grainshape formats`) and docs.
struct SurfaceFormat {
  std::string name;        ///< detect_surface_format's name
  std::string extensions;  ///< usual extensions, space separated
  std::string description; ///< format and the instruments / software that write it
  bool read = false;       ///< read_surface reads it
  bool write = false;      ///< a writer exists (X3P, CSV)
  bool channels = false;   ///< several channels, chosen with SurfaceReadOptions::channel
  std::string metadata;    ///< what SurfaceMetadata keeps, or why the format is not read
};

/// Every format read_surface knows, read or refused.
[[nodiscard]] std::vector<SurfaceFormat> surface_formats();

/// The extensions read_surface knows.
[[nodiscard]] std::vector<std::string> surface_extensions();

/// Reads `input` with read_surface and writes it as X3P (write_x3p); a profile is written as a one-row map.
/// The source's vendor, instrument, software, date and channel go into X3P's Record2.
/// \throw IOError for unreadable input, a channel that is not a height (phase, amplitude), or write errors.
void convert_to_x3p(const std::string& input, const std::string& output, const SurfaceReadOptions& options = {});

} // namespace grainshape::roughness
