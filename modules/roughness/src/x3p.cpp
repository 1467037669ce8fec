#include "grainshape/roughness/x3p.h"

#include "internal/md5.h"
#include "internal/reader_util.h"
#include "internal/text_io.h"

#include <pugixml.hpp>
#include <zip.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

namespace grainshape::roughness {

using internal::fail;

namespace {

static_assert(std::endian::native == std::endian::little, "X3P binary data is little-endian");

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
using ZipPtr = std::unique_ptr<zip_t, ZipCloser>;

std::string read_entry(zip_t* z, const std::string& path, const std::string& name) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat(z, name.c_str(), 0, &st) != 0) fail(path, "no " + name + " in the archive");
  // The sizes come from the archive's directory: a corrupt one may claim gigabytes. Deflate expands at most
  // 1032:1, so a claim beyond that of the compressed size cannot be true; refuse it before allocating.
  if ((st.valid & ZIP_STAT_SIZE) == 0) fail(path, name + ": the archive does not give its size");
  if ((st.valid & ZIP_STAT_COMP_SIZE) != 0 && st.size > 1032 * st.comp_size + 65536)
    fail(path, name + " claims " + std::to_string(st.size) + " bytes from " + std::to_string(st.comp_size) +
                   " compressed (corrupt archive)");
  zip_file_t* f = zip_fopen(z, name.c_str(), 0);
  if (!f) fail(path, "cannot open " + name + " in the archive: " + zip_strerror(z));
  std::string data(static_cast<std::size_t>(st.size), '\0');
  const zip_int64_t got = zip_fread(f, data.data(), st.size);
  zip_fclose(f);
  if (got < 0 || static_cast<zip_uint64_t>(got) != st.size) fail(path, name + " is truncated or corrupt in the archive");
  return data;
}

std::string child_text(pugi::xml_node n, const char* name) { return internal::trim(n.child(name).text().as_string()).data(); }

double number(const std::string& path, pugi::xml_node n, const char* name, double fallback, bool required) {
  pugi::xml_node c = n.child(name);
  if (!c) {
    if (required) fail(path, std::string("main.xml: missing ") + n.name() + "/" + name);
    return fallback;
  }
  double v = 0;
  if (!internal::parse_double(c.text().as_string(), v) || !std::isfinite(v))
    fail(path, std::string("main.xml: ") + n.name() + "/" + name + " is not a number: '" + c.text().as_string() + "'");
  return v;
}

long long size_value(const std::string& path, pugi::xml_node dim, const char* name) {
  const double v = number(path, dim, name, 0, true);
  if (v < 1 || v != std::floor(v) || v > 1e9)
    fail(path, std::string("main.xml: MatrixDimension/") + name + " must be a positive integer, got " + dim.child(name).text().as_string());
  return static_cast<long long>(v);
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

} // namespace

X3pContent read_x3p(const std::string& path) {
  {
    // libzip's own message for a missing file is vaguer than errno's.
    std::FILE* probe = std::fopen(path.c_str(), "rb");
    if (!probe) fail(path, std::string("cannot open (") + std::strerror(errno) + ")");
    std::fclose(probe);
  }
  int err = 0;
  ZipPtr z(zip_open(path.c_str(), ZIP_RDONLY, &err));
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string msg = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    fail(path, "not an X3P archive (" + msg + ")");
  }
  const std::string xml = read_entry(z.get(), path, "main.xml");
  pugi::xml_document doc;
  const pugi::xml_parse_result pr = doc.load_buffer(xml.data(), xml.size());
  if (!pr) fail(path, std::string("main.xml: XML error: ") + pr.description() + " at byte " + std::to_string(pr.offset));
  pugi::xml_node root = doc.first_child();
  if (!root) fail(path, "main.xml: empty document");
  pugi::xml_node r1 = root.child("Record1"), r3 = root.child("Record3");
  if (!r1 || !r3) fail(path, "main.xml: missing Record1 or Record3");
  const std::string feature = upper(child_text(r1, "FeatureType"));
  if (feature == "PCL") fail(path, "X3P point clouds (FeatureType PCL) are not supported; grid them first");
  if (feature != "SUR" && feature != "PRF") fail(path, "main.xml: unknown FeatureType '" + feature + "'");
  pugi::xml_node axes = r1.child("Axes");
  pugi::xml_node cx = axes.child("CX"), cy = axes.child("CY"), cz = axes.child("CZ");
  if (!cx || !cy || !cz) fail(path, "main.xml: missing Record1/Axes/CX, CY or CZ");
  for (pugi::xml_node a : {cx, cy})
    if (upper(child_text(a, "AxisType")) != "I")
      fail(path, std::string("main.xml: axis ") + a.name() + " is not incremental (AxisType I); point clouds are not supported");
  const double dx = number(path, cx, "Increment", 1.0, true);
  const double dy = number(path, cy, "Increment", 1.0, feature == "SUR");
  const double x0 = number(path, cx, "Offset", 0.0, false), y0 = number(path, cy, "Offset", 0.0, false);
  const double z_inc = number(path, cz, "Increment", 1.0, false), z_off = number(path, cz, "Offset", 0.0, false);
  const std::string type = upper(child_text(cz, "DataType"));
  pugi::xml_node dim = r3.child("MatrixDimension");
  if (!dim) fail(path, "main.xml: missing Record3/MatrixDimension");
  const long long nx = size_value(path, dim, "SizeX"), ny = size_value(path, dim, "SizeY"), nz = size_value(path, dim, "SizeZ");
  if (nz != 1) fail(path, "main.xml: SizeZ = " + std::to_string(nz) + " (only single-layer maps are supported)");
  if (!(dx > 0) || !(dy > 0)) fail(path, "main.xml: CX/CY Increment must be > 0");
  const long long n = nx * ny;

  std::vector<double> values(static_cast<std::size_t>(n));
  std::vector<char> valid(static_cast<std::size_t>(n), 1);
  pugi::xml_node link = r3.child("DataLink");
  pugi::xml_node list = r3.child("DataList");
  if (link) {
    const std::string name = child_text(link, "PointDataLink");
    if (name.empty()) fail(path, "main.xml: empty Record3/DataLink/PointDataLink");
    const std::string bin = read_entry(z.get(), path, name);
    std::size_t bytes = 0;
    if (type == "D") bytes = 8;
    else if (type == "F" || type == "L") bytes = 4;
    else if (type == "I") bytes = 2;
    else fail(path, "main.xml: unknown CZ DataType '" + type + "' (expected D, F, L or I)");
    if (bin.size() != static_cast<std::size_t>(n) * bytes)
      fail(path, name + " has " + std::to_string(bin.size()) + " bytes, main.xml's SizeX x SizeY = " + std::to_string(nx) +
                     " x " + std::to_string(ny) + " of type " + type + " needs " + std::to_string(static_cast<std::size_t>(n) * bytes));
    const std::string md5 = child_text(link, "MD5ChecksumPointData");
    if (!md5.empty()) {
      std::string want = md5;
      std::transform(want.begin(), want.end(), want.begin(), [](unsigned char c) { return std::tolower(c); });
      if (internal::md5_hex(bin) != want) fail(path, name + ": MD5 checksum mismatch (data corrupt)");
    }
    const char* p = bin.data();
    for (long long k = 0; k < n; ++k) {
      double v = 0;
      if (bytes == 8) { std::memcpy(&v, p + 8 * k, 8); }
      else if (type == "F") { float f; std::memcpy(&f, p + 4 * k, 4); v = f; }
      else if (type == "L") { std::int32_t i; std::memcpy(&i, p + 4 * k, 4); v = i * z_inc + z_off; }
      else { std::int16_t i; std::memcpy(&i, p + 2 * k, 2); v = i * z_inc + z_off; }
      if (type == "D" || type == "F") v = v * z_inc + z_off;
      values[k] = v;
      if (!std::isfinite(v)) valid[k] = 0;
    }
    const std::string vname = child_text(link, "ValidPointsLink");
    if (!vname.empty()) {
      const std::string vb = read_entry(z.get(), path, vname);
      if (vb.size() < static_cast<std::size_t>((n + 7) / 8))
        fail(path, vname + " has " + std::to_string(vb.size()) + " bytes, " + std::to_string((n + 7) / 8) + " needed for the validity bits");
      for (long long k = 0; k < n; ++k)
        if (!((static_cast<unsigned char>(vb[k / 8]) >> (k % 8)) & 1u)) valid[k] = 0;
    }
  } else if (list) {
    long long k = 0;
    for (pugi::xml_node d = list.child("Datum"); d; d = d.next_sibling("Datum")) {
      if (k >= n) fail(path, "main.xml: DataList has more than SizeX x SizeY = " + std::to_string(n) + " points");
      const std::string_view t = internal::trim(d.text().as_string());
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!t.empty() && !internal::parse_double(t, v)) fail(path, "main.xml: Datum " + std::to_string(k) + " is not a number");
      if (!std::isfinite(v)) valid[k] = 0;
      values[k++] = v * z_inc + z_off;
    }
    if (k != n) fail(path, "main.xml: DataList has " + std::to_string(k) + " points, SizeX x SizeY = " + std::to_string(n));
  } else {
    fail(path, "main.xml: Record3 has neither DataLink nor DataList");
  }
  const bool any_invalid = std::find(valid.begin(), valid.end(), 0) != valid.end();
  if (std::find(valid.begin(), valid.end(), 1) == valid.end()) fail(path, "no valid points");

  SurfaceMetadata md;
  md.format = "X3P";
  if (pugi::xml_node r2 = root.child("Record2")) {
    md.date = child_text(r2, "Date");
    pugi::xml_node ins = r2.child("Instrument");
    md.vendor = child_text(ins, "Manufacturer");
    md.instrument = child_text(ins, "Model");
    md.software = child_text(ins, "Version");
    md.comment = child_text(r2, "Comment");
  }
  if (feature == "PRF" || ny == 1) {
    if (feature == "PRF" && ny != 1) fail(path, "main.xml: profile (PRF) with SizeY = " + std::to_string(ny));
    if (feature == "PRF") {
      Profile p;
      p.z = Eigen::Map<const Eigen::VectorXd>(values.data(), nx);
      if (any_invalid) {
        p.valid.resize(nx);
        for (long long k = 0; k < nx; ++k) p.valid(k) = valid[k] != 0;
      }
      p.dx = dx;
      p.x0 = x0;
      p.units = "m";
      p.metadata = md;
      return p;
    }
  }
  HeightMap m;
  m.metadata = md;
  m.z = Eigen::Map<const HeightGrid>(values.data(), ny, nx);
  if (any_invalid) {
    m.valid.resize(ny, nx);
    for (long long k = 0; k < n; ++k) m.valid(k / nx, k % nx) = valid[k] != 0;
  }
  m.dx = dx;
  m.dy = dy;
  m.x0 = x0;
  m.y0 = y0;
  m.units = "m";
  return m;
}

HeightMap read_x3p_map(const std::string& path) {
  X3pContent c = read_x3p(path);
  if (auto* m = std::get_if<HeightMap>(&c)) return std::move(*m);
  fail(path, "holds a profile (FeatureType PRF), not an areal map");
}

namespace {
std::string xml_escaped(const std::string& t) {
  std::string o;
  for (char c : t) {
    switch (c) {
    case '&': o += "&amp;"; break;
    case '<': o += "&lt;"; break;
    case '>': o += "&gt;"; break;
    case '"': o += "&quot;"; break;
    default:
      if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') o += c; // control bytes are not allowed in XML 1.0
    }
  }
  return o;
}

/// ISO 8601 "YYYY-MM-DDTHH:MM:SS" as X3P's xsd:dateTime wants it, parsed from the instrument's date text; a date
/// that does not parse becomes the epoch (the source's own spelling of the date goes into the comment).
std::string x3p_date(const std::string& d) {
  const std::string iso = internal::iso8601_date(d);
  return iso.empty() ? "1970-01-01T00:00:00" : iso;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
} // namespace

void write_x3p(const std::string& path, const HeightMap& map) {
  validate(map, path);
  double scale = metres_per_unit(map.units);
  if (scale == 0) scale = 1.0;
  const Eigen::Index ny = map.rows(), nx = map.cols(), n = nx * ny;
  std::string data(static_cast<std::size_t>(n) * 8, '\0');
  std::string vbits;
  if (map.has_mask()) vbits.assign(static_cast<std::size_t>((n + 7) / 8), '\0');
  for (Eigen::Index i = 0; i < ny; ++i)
    for (Eigen::Index j = 0; j < nx; ++j) {
      const Eigen::Index k = i * nx + j;
      const bool ok = map.is_valid(i, j);
      const double v = ok ? map.z(i, j) * scale : std::numeric_limits<double>::quiet_NaN();
      std::memcpy(data.data() + 8 * k, &v, 8);
      if (ok && map.has_mask()) vbits[k / 8] = static_cast<char>(vbits[k / 8] | (1 << (k % 8)));
    }
  const SurfaceMetadata& md = map.metadata;
  std::string comment;
  if (!md.format.empty()) comment = "converted by grainshape from " + md.format;
  if (!md.channel.empty()) comment += (comment.empty() ? "" : "; ") + std::string("channel ") + md.channel;
  if (!md.date.empty() && x3p_date(md.date) != md.date)
    comment += (comment.empty() ? "" : "; ") + std::string("date ") + md.date;
  if (!md.comment.empty()) comment += (comment.empty() ? "" : "; ") + md.comment;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\" ?>\n"
    << "<p:ISO5436_2 xmlns:p=\"http://www.opengps.eu/2008/ISO5436_2\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.opengps.eu/2008/ISO5436_2 "
       "http://www.opengps.eu/2008/ISO5436_2/ISO5436_2.xsd\">\n"
    << "  <Record1>\n    <Revision>ISO5436 - 2000</Revision>\n    <FeatureType>SUR</FeatureType>\n    <Axes>\n"
    << "      <CX><AxisType>I</AxisType><DataType>D</DataType><Increment>" << fmt(map.dx * scale)
    << "</Increment><Offset>" << fmt(map.x0 * scale) << "</Offset></CX>\n"
    << "      <CY><AxisType>I</AxisType><DataType>D</DataType><Increment>" << fmt(map.dy * scale)
    << "</Increment><Offset>" << fmt(map.y0 * scale) << "</Offset></CY>\n"
    << "      <CZ><AxisType>A</AxisType><DataType>D</DataType></CZ>\n    </Axes>\n  </Record1>\n"
    << "  <Record2>\n    <Date>" << x3p_date(md.date) << "</Date>\n    <Instrument><Manufacturer>"
    << xml_escaped(md.vendor.empty() ? "grainshape" : md.vendor) << "</Manufacturer><Model>"
    << xml_escaped(md.instrument.empty() ? (md.vendor.empty() ? "grainshape roughness" : "not available")
                                         : md.instrument)
    << "</Model><Serial>not available</Serial><Version>" << xml_escaped(md.software.empty() ? "1" : md.software)
    << "</Version></Instrument>\n"
    << "    <CalibrationDate>1970-01-01T00:00:00</CalibrationDate>\n"
    << "    <ProbingSystem><Type>Software</Type><Identification>not available</Identification></ProbingSystem>\n"
    << "    <Comment>" << xml_escaped(comment) << "</Comment>\n  </Record2>\n"
    << "  <Record3>\n    <MatrixDimension><SizeX>" << nx << "</SizeX><SizeY>" << ny
    << "</SizeY><SizeZ>1</SizeZ></MatrixDimension>\n"
    << "    <DataLink>\n      <PointDataLink>bindata/data.bin</PointDataLink>\n"
    << "      <MD5ChecksumPointData>" << internal::md5_hex(data) << "</MD5ChecksumPointData>\n";
  if (map.has_mask())
    x << "      <ValidPointsLink>bindata/valid.bin</ValidPointsLink>\n      <MD5ChecksumValidPoints>"
      << internal::md5_hex(vbits) << "</MD5ChecksumValidPoints>\n";
  x << "    </DataLink>\n  </Record3>\n  <Record4>\n    <ChecksumFile>md5checksum.hex</ChecksumFile>\n  </Record4>\n</p:ISO5436_2>\n";
  const std::string xml = x.str();
  const std::string sum = internal::md5_hex(xml) + " *main.xml\n";

  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!z) fail(path, "cannot create the archive (libzip error " + std::to_string(err) + ")");
  const auto add = [&](const char* name, const std::string& bytes) {
    zip_source_t* s = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
    if (!s || zip_file_add(z, name, s, ZIP_FL_OVERWRITE) < 0) {
      if (s) zip_source_free(s);
      const std::string msg = zip_strerror(z);
      zip_discard(z);
      fail(path, std::string("cannot add ") + name + ": " + msg);
    }
  };
  add("main.xml", xml);
  add("md5checksum.hex", sum);
  add("bindata/data.bin", data);
  if (map.has_mask()) add("bindata/valid.bin", vbits);
  if (zip_close(z) != 0) {
    const std::string msg = zip_strerror(z);
    zip_discard(z);
    fail(path, "cannot write the archive: " + msg);
  }
}

} // namespace grainshape::roughness
