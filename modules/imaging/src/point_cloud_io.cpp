#include "grainshape/imaging/point_cloud_io.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/io.h"
#include "internal/text_tokens.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace grainshape::imaging {

namespace {

std::string lower_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

PointCloud to_cloud(const std::vector<double>& p, const std::vector<double>& n) {
  PointCloud c;
  const auto rows = static_cast<Eigen::Index>(p.size() / 3);
  c.points = Eigen::Map<const Vertices>(p.data(), rows, 3);
  if (!n.empty()) c.normals = Eigen::Map<const Vertices>(n.data(), rows, 3);
  return c;
}

/// Column names of a header comment ("//X,Y,Z,R,G,B,Nx,Ny,Nz" as CloudCompare writes it, or
/// "# x y z nx ny nz"): lower case, empty when the comment names no x, y and z.
std::vector<std::string> header_names(std::string_view comment) {
  std::vector<std::string> names;
  std::string cur;
  for (const char c : comment) {
    if (c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r') {
      if (!cur.empty()) names.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  if (!cur.empty()) names.push_back(cur);
  const auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  if (!has("x") || !has("y") || !has("z")) names.clear();
  return names;
}

std::string column_list(const std::vector<std::size_t>& columns) {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) s += (i ? ", " : "") + std::to_string(columns[i] + 1);
  return s;
}

PointCloud read_xyz(const std::string& path, const PointCloudReadOptions& options) {
  const std::string text = internal::read_whole_file(path);
  std::vector<double> all; // every value of every point line, `columns` per line
  std::vector<std::string> names; // from a header comment before the first point
  std::size_t columns = 0;
  std::size_t pos = 0, line_no = 0;
  std::vector<double> values;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) continue;
    line.remove_prefix(b);
    if (line[0] == '#' || line.rfind("//", 0) == 0) {
      if (columns == 0 && names.empty()) names = header_names(line.substr(line[0] == '#' ? 1 : 2));
      continue;
    }
    values.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == ',' || line[j] == '\r')) ++j;
      double v = 0;
      const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + j, v);
      if (ec != std::errc() || ptr != line.data() + j || !std::isfinite(v))
        throw IOError(path + ": line " + std::to_string(line_no) + ": expected a finite number, got '" +
                      std::string(line.substr(i, j - i)) + "'");
      values.push_back(v);
      i = j;
    }
    if (values.size() < 3)
      throw IOError(path + ": line " + std::to_string(line_no) + ": expected 'x y z' or 'x y z nx ny nz', got " +
                    std::to_string(values.size()) + (values.size() == 1 ? " value" : " values"));
    if (columns == 0) columns = values.size();
    if (values.size() != columns)
      throw IOError(path + ": line " + std::to_string(line_no) + ": " + std::to_string(values.size()) +
                    " values where the earlier lines have " + std::to_string(columns));
    all.insert(all.end(), values.begin(), values.end());
  }
  if (all.empty()) throw IOError(path + ": no points in the file");
  const std::size_t n = all.size() / columns;

  // Which columns hold the coordinates and the normals.
  std::size_t xyz[3] = {0, 1, 2};
  std::ptrdiff_t normal = -1; // first of three normal columns
  PointCloud cloud;
  if (!names.empty() && names.size() != columns) {
    cloud.warnings.push_back(path + ": the header comment names " + std::to_string(names.size()) + " columns, the points have " +
                             std::to_string(columns) + "; header ignored");
    names.clear();
  }
  const auto column_of = [&](const char* name) {
    return static_cast<std::ptrdiff_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  if (!names.empty()) {
    for (int k = 0; k < 3; ++k) xyz[k] = static_cast<std::size_t>(column_of(k == 0 ? "x" : k == 1 ? "y" : "z"));
  }
  switch (options.xyz_normals) {
  case XyzNormals::None: break;
  case XyzNormals::Columns:
    if (options.normal_column < 0 || static_cast<std::size_t>(options.normal_column) + 3 > columns)
      throw IOError(path + ": normals asked for in columns " + std::to_string(options.normal_column + 1) + "-" +
                    std::to_string(options.normal_column + 3) + ", but the points have " + std::to_string(columns) + " values");
    normal = options.normal_column;
    break;
  case XyzNormals::Auto:
    if (!names.empty()) {
      const auto nx = column_of("nx"), ny = column_of("ny"), nz = column_of("nz");
      // column_of gives `columns` for a missing name: nz must be found too, else "x y z nx ny" would take
      // the column after ny, past the end of the last point's values.
      if (nz < static_cast<std::ptrdiff_t>(columns) && ny == nx + 1 && nz == nx + 2) normal = nx;
    } else if (columns == 6) {
      // x y z r g b (CloudCompare's colour export) has the same shape as x y z nx ny nz: integer
      // values above 1 in all three columns are colours, not normals.
      bool integers = true, above_one = false;
      for (std::size_t i = 0; i < n && integers; ++i)
        for (std::size_t k = 3; k < 6; ++k) {
          const double v = all[i * 6 + k];
          integers = integers && v == std::floor(v) && v >= 0 && v <= 65535;
          above_one = above_one || v > 1;
        }
      if (!(integers && above_one)) normal = 3;
    }
    break;
  }
  std::vector<std::size_t> ignored;
  for (std::size_t c = 0; c < columns; ++c) {
    const bool used = c == xyz[0] || c == xyz[1] || c == xyz[2] ||
                      (normal >= 0 && c >= static_cast<std::size_t>(normal) && c < static_cast<std::size_t>(normal) + 3);
    if (!used) ignored.push_back(c);
  }
  if (!ignored.empty())
    cloud.warnings.push_back(path + ": " + std::to_string(n) + " points with " + std::to_string(columns) + " values each: column" +
                             (ignored.size() == 1 ? " " : "s ") + column_list(ignored) +
                             " (colours, scalar fields) ignored; only x y z" + (normal >= 0 ? " and the normals" : "") + " are read");
  std::vector<double> p(3 * n), nn(normal >= 0 ? 3 * n : 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      p[3 * i + k] = all[i * columns + xyz[k]];
      if (normal >= 0) nn[3 * i + k] = all[i * columns + static_cast<std::size_t>(normal) + k];
    }
  PointCloud out = to_cloud(p, nn);
  out.warnings = std::move(cloud.warnings);
  return out;
}

} // namespace

bool is_point_cloud_path(const std::string& path) {
  const std::string e = lower_extension(path);
  if (e == ".xyz" || e == ".pwn") return true;
  if (e != ".ply") return false;
  try {
    return ply_face_count(path) == 0; // reads the header only
  } catch (const IOError&) {
    return false; // missing, not PLY or malformed: let the mesh reader report the problem
  }
}

PointCloud read_point_cloud(const std::string& path, const PointCloudReadOptions& options) {
  const std::string e = lower_extension(path);
  if (e == ".xyz" || e == ".pwn") return read_xyz(path, options);
  if (e == ".ply") { // core's PLY parser; faces, if any, are ignored
    PlyVertices ply = read_ply_vertices(path);
    PointCloud c;
    c.points = std::move(ply.V);
    c.normals = std::move(ply.N);
    c.warnings = std::move(ply.warnings);
    return c;
  }
  throw IOError(path + ": not a point cloud file (.xyz, .pwn, .ply)");
}

void write_xyz(const std::string& path, const PointCloud& cloud) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw IOError(path + ": cannot write the file");
  const bool n = cloud.has_normals();
  for (Eigen::Index i = 0; i < cloud.points.rows(); ++i) {
    std::fprintf(f, "%.17g %.17g %.17g", cloud.points(i, 0), cloud.points(i, 1), cloud.points(i, 2));
    if (n) std::fprintf(f, " %.17g %.17g %.17g", cloud.normals(i, 0), cloud.normals(i, 1), cloud.normals(i, 2));
    std::fputc('\n', f);
  }
  if (std::fclose(f) != 0) throw IOError(path + ": cannot write the file");
}

} // namespace grainshape::imaging
