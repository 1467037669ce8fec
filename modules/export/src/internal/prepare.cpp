#include "internal/prepare.h"

#include "grainshape/core/convex_hull.h"
#include "grainshape/core/exceptions.h"
#include "grainshape/core/transforms.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace grainshape {

double metres_per(LengthUnit unit) { return unit == LengthUnit::Metre ? 1.0 : 1e-3; }

std::string unit_symbol(LengthUnit unit) { return unit == LengthUnit::Metre ? "m" : "mm"; }

std::optional<LengthUnit> parse_length_unit(const std::string& text) {
  if (text == "m" || text == "metre" || text == "meter") return LengthUnit::Metre;
  if (text == "mm" || text == "millimetre" || text == "millimeter") return LengthUnit::Millimetre;
  return std::nullopt;
}

void validate_export_options(const ExportOptions& options) {
  if (!options.input_unit)
    throw InvalidInputError("export: the input length unit must be given (m or mm); it is never assumed");
  if (!std::isfinite(options.density) || options.density <= 0)
    throw InvalidInputError("export: density must be given as a finite number > 0 (mass per unit volume of the "
                            "output units); it is never assumed");
  if (options.name.empty()) throw InvalidInputError("export: empty name");
  for (const char c : options.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InvalidInputError("export: name '" + options.name + "' may hold only letters, digits and '_'");
}

double length_scale(const ExportOptions& options) {
  validate_export_options(options);
  return metres_per(*options.input_unit) / metres_per(options.output_unit);
}

namespace internal {

PreparedClump prepare_clump(const Clump& clump, const ExportOptions& options, const std::string& name,
                            bool templates_only) {
  const double s = length_scale(options);
  validate_clump(clump, name);
  Clump scaled = clump;
  scaled.centres *= s;
  scaled.radii *= s;
  const UnionProperties u = union_properties(scaled, {options.density});
  PreparedClump p;
  p.clump = scaled;
  if (options.original_pose && !templates_only) {
    p.info.pose = ExportPose{};
  } else {
    // x_written = Aᵀ (x − c), so x = A x_written + c.
    const Eigen::Matrix3d A = u.principal_axes;
    for (Eigen::Index i = 0; i < scaled.size(); ++i)
      p.clump.centres.row(i) = (A.transpose() * (scaled.centres.row(i).transpose() - u.centroid)).transpose();
    p.info.pose.rotation = A;
    p.info.pose.translation = u.centroid;
  }
  p.props = union_properties(p.clump, {options.density});
  p.info.name = name;
  p.info.volume = p.props.volume;
  p.info.mass = p.props.mass;
  p.info.centroid = p.props.centroid;
  p.info.principal_moments = u.principal_moments; // frame-independent; from the original (unrotated) run
  p.info.elements = p.clump.size();
  return p;
}

PreparedMesh prepare_mesh(const Mesh& mesh, const ExportOptions& options, const std::string& name,
                          bool templates_only) {
  const double s = length_scale(options);
  const Mesh m = scaled(mesh, s);
  PreparedMesh p;
  if (options.original_pose && !templates_only) {
    p.mesh = m;
  } else {
    PrincipalPose pose;
    p.mesh = to_principal_axes(m, &pose);
    p.info.pose.rotation = pose.rotation.transpose();
    p.info.pose.translation = pose.translation;
  }
  MassPropertiesOptions mo;
  mo.density = options.density;
  p.props = mass_properties(p.mesh, mo);
  if (p.props.volume <= 0)
    throw TopologyError(name + ": the surface encloses a non-positive volume (inward-oriented?)");
  p.info.name = name;
  p.info.volume = p.props.volume;
  p.info.mass = p.props.mass;
  p.info.centroid = p.props.centroid;
  p.info.principal_moments = p.props.principal_moments;
  p.info.elements = p.mesh.num_vertices();
  return p;
}

std::string item_name(const ExportOptions& options, std::size_t index, std::size_t count) {
  return count == 1 ? options.name : options.name + "_" + std::to_string(index + 1);
}

std::string fmt(double value) {
  if (value == 0) return "0";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IOError(path + ": cannot open for writing");
  out << text;
  out.close();
  if (!out) throw IOError(path + ": write failed");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IOError(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

void add_sphere(Clump& clump, const std::vector<std::string>& t, const std::string& path, std::size_t line) {
  clump.add(Eigen::Vector3d(parse_double(t[0], path, line), parse_double(t[1], path, line),
                            parse_double(t[2], path, line)),
            parse_double(t[3], path, line));
}

std::vector<std::string> itasca_commands(const std::string& path) {
  const auto lines = split_lines(read_text(path));
  std::vector<std::string> commands;
  std::string cur;
  for (const auto& raw : lines) {
    std::string line = raw.substr(0, raw.find(';'));
    const auto cont = line.find("...");
    const bool continues = cont != std::string::npos;
    if (continues) line = line.substr(0, cont);
    cur += ' ' + line;
    if (!continues) {
      if (!tokens(cur).empty()) commands.push_back(cur);
      cur.clear();
    }
  }
  return commands;
}

std::vector<std::string> tokens(const std::string& line, bool commas) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : line) {
    if (c == ' ' || c == '\t' || (commas && c == ',')) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double parse_double(const std::string& token, const std::string& path, std::size_t line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(token, &used);
    if (used == token.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw IOError(path + ": line " + std::to_string(line) + ": '" + token + "' is not a finite number");
}

ConvexPolytope convex_polytope(const Mesh& mesh) {
  const ConvexHull hull = convex_hull(mesh.V);
  const Mesh& h = hull.mesh;
  ConvexPolytope P;
  P.V = h.V;
  const double scale = (h.V.colwise().maxCoeff() - h.V.colwise().minCoeff()).norm();
  // Group triangles by plane: normals within 1e-9 and offsets within 1e-9 × diagonal.
  std::vector<int> group(h.num_faces(), -1);
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (Eigen::Index f = 0; f < h.num_faces(); ++f) {
    const Eigen::Vector3d a = h.V.row(h.F(f, 0)), b = h.V.row(h.F(f, 1)), c = h.V.row(h.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const double d = n.dot((a + b + c) / 3);
    for (std::size_t g = 0; g < normals.size(); ++g)
      if ((normals[g] - n).norm() < 1e-9 && std::abs(offsets[g] - d) < 1e-9 * scale) {
        group[f] = static_cast<int>(g);
        break;
      }
    if (group[f] < 0) {
      group[f] = static_cast<int>(normals.size());
      normals.push_back(n);
      offsets.push_back(d);
    }
  }
  // Boundary loop of each group (an edge whose reverse is also in the group is interior).
  std::vector<std::vector<int>> loops(normals.size());
  for (std::size_t g = 0; g < normals.size(); ++g) {
    std::map<std::pair<int, int>, int> count;
    for (Eigen::Index f = 0; f < h.num_faces(); ++f)
      if (group[f] == static_cast<int>(g))
        for (int k = 0; k < 3; ++k) count[{h.F(f, k), h.F(f, (k + 1) % 3)}]++;
    std::map<int, int> next;
    for (const auto& [e, n] : count)
      if (!count.count({e.second, e.first})) next[e.first] = e.second;
    if (next.empty()) continue;
    int start = next.begin()->first, v = start;
    do {
      loops[g].push_back(v);
      v = next.at(v);
    } while (v != start && loops[g].size() <= next.size());
  }
  // Drop vertices that lie on a straight edge (hull triangulations may keep points on edges) — but
  // only where they are collinear in every loop through them: faces coplanar only to rounding (a
  // float32 mesh) can make a vertex a corner of one face and a straight point of its neighbour, and
  // dropping it from one loop alone left a T-junction (an open polytope).
  std::vector<char> corner(static_cast<std::size_t>(h.V.rows()), 0);
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Eigen::Vector3d p0 = h.V.row(loop[(i + loop.size() - 1) % loop.size()]);
      const Eigen::Vector3d p1 = h.V.row(loop[i]);
      const Eigen::Vector3d p2 = h.V.row(loop[(i + 1) % loop.size()]);
      if ((p1 - p0).cross(p2 - p1).norm() > 1e-12 * scale * scale) corner[static_cast<std::size_t>(loop[i])] = 1;
    }
  for (std::size_t g = 0; g < normals.size(); ++g) {
    if (loops[g].empty()) continue;
    std::vector<int> clean;
    for (const int v : loops[g])
      if (corner[static_cast<std::size_t>(v)]) clean.push_back(v);
    // A sliver group whose third vertex lies on its neighbours' straight edge has no area left.
    if (clean.size() < 3) continue;
    P.faces.push_back(clean);
    P.normals.push_back(normals[g]);
    P.offsets.push_back(offsets[g]);
  }
  return P;
}

// A particle as YADE will simulate it: its convex hull when it is not convex (with a warning).
PreparedMesh prepare_convex(const Mesh& mesh, const ExportOptions& options, const std::string& name,
                                     bool templates_only, std::vector<std::string>& warnings) {
  PreparedMesh p = prepare_mesh(mesh, options, name, templates_only);
  const double deficit = non_convexity(p.mesh);
  if (deficit > 1e-9) {
    warnings.push_back(name + ": not convex (volume " + fmt(1 - deficit) +
                              " of its hull); its convex hull is written, as the engine needs a convex body");
    Mesh hull;
    const ConvexPolytope P = convex_polytope(p.mesh);
    // Triangulate the polygons to integrate the hull.
    hull.V = P.V;
    std::vector<std::array<int, 3>> tris;
    for (const auto& f : P.faces)
      for (std::size_t k = 1; k + 1 < f.size(); ++k) tris.push_back({f[0], f[k], f[k + 1]});
    hull.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (std::size_t t = 0; t < tris.size(); ++t) hull.F.row(static_cast<Eigen::Index>(t)) << tris[t][0], tris[t][1], tris[t][2];
    // Re-centre the hull on its own principal frame and compose the poses.
    ExportOptions same = options;
    same.input_unit = options.output_unit; // already scaled
    PreparedMesh h = prepare_mesh(hull, same, name, templates_only);
    h.info.pose.rotation = p.info.pose.rotation * h.info.pose.rotation;
    h.info.pose.translation = p.info.pose.rotation * h.info.pose.translation + p.info.pose.translation;
    return h;
  }
  return p;
}


double non_convexity(const Mesh& mesh) {
  const double v = signed_volume(mesh);
  const double vh = convex_hull(mesh.V).volume;
  return 1 - v / vh;
}

} // namespace internal
} // namespace grainshape
