#include "grainshape/roughness/surface_io.h"

#include "grainshape/roughness/al3d.h"
#include "grainshape/roughness/bruker_opdx.h"
#include "grainshape/roughness/digital_surf_sur.h"
#include "grainshape/roughness/frt.h"
#include "grainshape/roughness/grid_text.h"
#include "grainshape/roughness/gwyddion_gwy.h"
#include "grainshape/roughness/gwyddion_text.h"
#include "grainshape/roughness/hfm.h"
#include "grainshape/roughness/metropro.h"
#include "grainshape/roughness/molecular_imaging_mi.h"
#include "grainshape/roughness/nanofocus_nms.h"
#include "grainshape/roughness/nanoscope.h"
#include "grainshape/roughness/profile_text.h"
#include "grainshape/roughness/sensofar_plu.h"
#include "grainshape/roughness/truemap_tmd.h"
#include "grainshape/roughness/wyko_opd.h"
#include "grainshape/roughness/x3p.h"
#include "grainshape/roughness/xyz.h"

#include "internal/reader_util.h"
#include "internal/text_io.h"

#include <filesystem>
#include <fstream>

namespace grainshape::roughness {

namespace {

/// A Dektak export, or data lines of exactly two numbers: a profile.
bool looks_like_profile(const std::string& path) {
  const std::string text = internal::read_file(path);
  if (text.find("\nScan Data") != std::string::npos) return true;
  for (std::string_view line : internal::split_lines(text)) {
    const std::string_view t = internal::trim(line);
    if (t.empty() || t.front() == '#') continue;
    return internal::split_fields(t).size() == 2;
  }
  return false;
}

/// The first 8 KiB of the file: enough for every signature and header key detection looks at (a large mesh
/// handed to detection is not read whole).
std::string head_of(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) internal::fail(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) (void)internal::read_file(path); // its "cannot open (<reason>)" message
  std::string head(8192, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

bool starts(const std::string& s, std::string_view magic, std::size_t at = 0) {
  return s.size() >= at + magic.size() && std::string_view(s).substr(at, magic.size()) == magic;
}

/// Formats recognised but not read, and why.
const char* refusal(const std::string& format) {
  if (format == "mnt")
    return "Digital Surf MountainsMap .mnt documents (OLE containers with compressed studiables) are not read; export "
           "the studiable as .sur or .x3p";
  if (format == "datx")
    return "Zygo DATX (HDF5) is not read: this build has no HDF5 reader; export as MetroPro .dat or X3P from Mx";
  if (format == "vk4")
    return "Keyence VK4/VK6 files are not read (undocumented layout); export as CSV or X3P from the VK analyser";
  if (format == "lext")
    return "Olympus LEXT files (TIFF with private tags) are not read; export as CSV from the LEXT software";
  return nullptr;
}

HeightMap with_format(HeightMap m, const char* format) {
  if (m.metadata.format.empty()) m.metadata.format = format;
  return m;
}

} // namespace

std::string detect_surface_format(const std::string& path) {
  const std::string h = head_of(path);
  if (starts(h, "PK\x03\x04")) {
    // X3P is a zip archive holding main.xml; other zips (3MF meshes, VK6) are not X3P.
    if (internal::extension(path) == "vk6") return "vk4";
    if (h.find("main.xml") != std::string::npos || internal::extension(path) == "x3p") return "x3p";
    return "";
  }
  if (h.size() >= 4) {
    const auto* p = reinterpret_cast<const unsigned char*>(h.data());
    const std::uint32_t be =
        (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
    if (be == 0x881B036F || be == 0x881B0370 || be == 0x881B0371) return "metropro";
  }
  if (starts(h, std::string_view("AliconaImaging\0\r\n", 17))) return "al3d";
  if (starts(h, "DIGITAL SURF") || starts(h, "DSCOMPRESSED")) return "sur";
  if (starts(h, "FRTM_GLIDERV")) return "frt";
  if (starts(h, "Binary TrueMap Data File")) return "tmd";
  if (starts(h, "\\*File list")) return "nanoscope";
  if (starts(h, "fileType")) return "mi";
  if (starts(h, "Directory", 2)) return "opd";
  if (starts(h, "VCA DATA")) return "opdx";
  if (starts(h, "\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1")) return "mnt";
  if (starts(h, "\x89HDF\r\n\x1A\n")) return "datx";
  if (starts(h, "VK4_")) return "vk4";
  if (starts(h, "GWYP") || starts(h, "GWYO")) return "gwy";
  if (is_hfm(h)) return "hfm";
  if (is_gwyddion_text(h)) return "gwyddion-text";
  const std::string ext = internal::extension(path);
  if (ext == "plu" || ext == "apx") return "plu";
  if (ext == "nms") return "nms";
  if ((starts(h, "II*\0") || starts(h, "MM\0*")) && ext == "lext") return "lext";
  // Files named for a format with a signature but lacking it: that reader says what is wrong.
  if (ext == "x3p") return "x3p";
  if (ext == "dat") return "metropro";
  if (ext == "al3d") return "al3d";
  if (ext == "sur") return "sur";
  if (ext == "frt") return "frt";
  if (ext == "tmd") return "tmd";
  if (ext == "mi") return "mi";
  if (ext == "opd") return "opd";
  if (ext == "spm" || ext == "di") return "nanoscope";
  if (ext == "hfm") return "hfm";
  if (ext == "opdx") return "opdx";
  if (ext == "gwy") return "gwy";
  if (ext == "xyz") return "xyz";
  if (ext == "csv" || ext == "txt" || ext == "asc") return "text";
  return "";
}

Surface read_surface(const std::string& path, const SurfaceReadOptions& options) {
  const std::string format = detect_surface_format(path);
  const std::string& ch = options.channel;
  const bool multi = format == "nanoscope" || format == "mi" || format == "opd" || format == "opdx" || format == "gwy";
  if (!ch.empty() && !multi && !format.empty() && !refusal(format)) {
    // Single-channel formats: index 0 or their one name is accepted, anything else says what there is.
    (void)internal::select_channel(path, surface_channels(path), ch);
  }
  if (format == "x3p") {
    X3pContent c = read_x3p(path);
    if (auto* m = std::get_if<HeightMap>(&c)) {
      m->metadata.format = "X3P";
      return std::move(*m);
    }
    Profile p = std::get<Profile>(std::move(c));
    p.metadata.format = "X3P";
    return p;
  }
  if (format == "metropro") return with_format(read_metropro(path), "Zygo MetroPro");
  if (format == "al3d") return read_al3d(path);
  if (format == "sur") return read_digital_surf_sur(path);
  if (format == "frt") return read_frt(path);
  if (format == "tmd") return read_truemap_tmd(path);
  if (format == "nanoscope") return read_nanoscope(path, ch);
  if (format == "mi") return read_molecular_imaging(path, ch);
  if (format == "opd") return read_wyko_opd(path, ch);
  if (format == "opdx") {
    OpdxContent c = read_bruker_opdx(path, ch);
    if (auto* m = std::get_if<HeightMap>(&c)) return std::move(*m);
    return std::get<Profile>(std::move(c));
  }
  if (format == "gwy") return read_gwyddion_gwy(path, ch);
  if (format == "plu") return read_sensofar_plu(path);
  if (format == "nms") return read_nanofocus_nms(path);
  if (format == "hfm") return read_hfm(path);
  if (format == "gwyddion-text") return read_gwyddion_text(path);
  if (const char* why = refusal(format)) internal::fail(path, why);
  if (format == "xyz") {
    try {
      return with_format(read_xyz_grid(path), "x y z lattice");
    } catch (const IOError& e) {
      if (std::string(e.what()).find("not a uniform grid") == std::string::npos) throw;
    }
    try {
      return with_format(grid_points(read_xyz(path)), "x y z points (gridded)");
    } catch (const InvalidInputError& e) {
      internal::fail(path, e.what());
    }
  }
  if (format == "text") {
    if (looks_like_profile(path)) {
      Profile p = read_profile_text(path);
      if (p.metadata.format.empty()) p.metadata.format = "text profile";
      return p;
    }
    if (options.dx > 0) {
      // A step given by the caller fills in for a file without one; the file's own '# dx=' line wins.
      try {
        return with_format(read_grid_text(path), "text matrix");
      } catch (const IOError& e) {
        if (std::string(e.what()).find("no sampling step") == std::string::npos) throw;
      }
      GridTextOptions g;
      g.dx = options.dx;
      g.dy = options.dy;
      g.units = options.units;
      return with_format(read_grid_text(path, g), "text matrix");
    }
    return with_format(read_grid_text(path), "text matrix");
  }
  internal::fail(path, "unknown height-data format: no known signature and extension '." + internal::extension(path) +
                           "' (grainshape formats lists the known ones)");
}

std::vector<std::string> surface_channels(const std::string& path) {
  const std::string format = detect_surface_format(path);
  if (format == "nanoscope") return nanoscope_channels(path);
  if (format == "mi") return molecular_imaging_channels(path);
  if (format == "opd") return wyko_opd_channels(path);
  if (format == "opdx") return bruker_opdx_channels(path);
  if (format == "gwy") return gwyddion_gwy_channels(path);
  if (const char* why = refusal(format)) internal::fail(path, why);
  const Surface s = read_surface(path);
  const SurfaceMetadata& m =
      std::holds_alternative<HeightMap>(s) ? std::get<HeightMap>(s).metadata : std::get<Profile>(s).metadata;
  return m.channels.empty() ? std::vector<std::string>{""} : m.channels;
}

std::vector<SurfaceFormat> surface_formats() {
  const std::string basic = "heights (m), steps";
  return {
      {"x3p", "x3p", "ISO 25178-72 / ISO 5436-2 XML 3D surface profile (OpenGPS; most instruments export it)", true,
       true, false, basic + ", mask; writes vendor, instrument, date, channel into Record2"},
      {"metropro", "dat", "Zygo MetroPro binary (NewView, GPI interferometers)", true, false, false, basic + ", mask"},
      {"text", "csv txt asc", "text matrix (rows = y) with '# dx= dy= units=' header; Bruker Dektak CSV profiles", true,
       true, false, "steps and unit from the header or options"},
      {"xyz", "xyz", "x y z points (lattice or scattered, gridded by inverse-distance weighting)", true, false, false,
       "heights"},
      {"gwyddion-text", "txt", "Gwyddion 'Export Text' (English or German header)", true, false, false,
       "channel name, Width/Height (any SI prefix), value unit"},
      {"al3d", "al3d", "Alicona AL3D (InfiniteFocus, MeasureSuite)", true, false, false,
       "vendor, software (CreatingApplication), invalid pixels as missing"},
      {"plu", "plu apx", "Sensofar PLu / SensoSCAN confocal and interferometric topography", true, false, false,
       "vendor, date, comment, objective index, 1000001 as missing"},
      {"sur", "sur", "Digital Surf SUR (MountainsMap exports, many profilometers)", true, false, false,
       "object name as channel, operator as instrument, date, comment, non-measured points"},
      {"nms", "nms", "NanoFocus µsurf NMS confocal topography", true, false, false, "vendor, software, channel name"},
      {"frt", "frt", "FRT MicroProf (versions 1.00 and 1.01)", true, false, false, "vendor, version, missing points"},
      {"nanoscope", "spm 001 002 di", "Bruker / Veeco / Digital Instruments NanoScope AFM (v4.3 and later)", true,
       false, true, "vendor, microscope, software version, date, channel names; non-height channels keep their unit"},
      {"mi", "mi", "Molecular Imaging / Agilent PicoView AFM images", true, false, true,
       "software version, acquisition date, buffer labels as channels, non-height units"},
      {"opd", "opd", "Veeco / Bruker Wyko OPD (Vision; NT, Contour interferometers)", true, false, true,
       "date, time, title, array names as channels, missing points"},
      {"tmd", "tmd", "TrueMap / GelSight TMD v2.0", true, false, false, "vendor, software comment, offsets"},
      {"hfm", "hfm", "HFM line scans ('X;Y;valid' text, Jenoptik / HommelMap exports)", true, false, false,
       "profile in metres, valid flags as missing points"},
      {"opdx", "opdx", "Bruker OPDx (Vision64: Dektak XT profilometers, ContourX interferometers), maps and line scans",
       true, false, true, "vendor, instrument name, date and time, height channels (primary first)"},
      {"mnt", "mnt", "Digital Surf MountainsMap document", false, false, false, refusal("mnt")},
      {"datx", "datx", "Zygo DATX (HDF5, Mx)", false, false, false, refusal("datx")},
      {"vk4", "vk4 vk6", "Keyence VK-X confocal", false, false, false, refusal("vk4")},
      {"lext", "lext", "Olympus LEXT OLS", false, false, false, refusal("lext")},
      {"gwy", "gwy", "Gwyddion 2 native (GWYP serialisation; any instrument Gwyddion imports)", true, false, true,
       "channel titles, SI units (non-length z in value_unit), offsets; masks (selections) not read"},
  };
}

std::vector<std::string> surface_extensions() {
  return {"x3p", "dat", "csv", "txt", "asc", "xyz", "al3d", "plu",  "apx", "sur",
          "nms", "frt", "spm", "001", "di",  "mi",  "opd",  "opdx", "tmd", "hfm"};
}

void convert_to_x3p(const std::string& input, const std::string& output, const SurfaceReadOptions& options) {
  Surface s = read_surface(input, options);
  HeightMap m;
  if (auto* p = std::get_if<Profile>(&s)) {
    m.z = p->z.transpose();
    if (p->has_mask()) m.valid = p->valid.transpose();
    m.dx = m.dy = p->dx;
    m.x0 = p->x0;
    m.units = p->units;
    m.metadata = p->metadata;
  } else {
    m = std::move(std::get<HeightMap>(s));
  }
  if (!m.metadata.value_unit.empty())
    internal::fail(input, "channel '" + m.metadata.channel + "' holds " + m.metadata.value_unit +
                              ", not heights; X3P stores heights (choose a height channel)");
  if (metres_per_unit(m.units) == 0)
    internal::fail(input, "unknown length unit '" + m.units + "': cannot write X3P in metres");
  write_x3p(output, m);
}

} // namespace grainshape::roughness
