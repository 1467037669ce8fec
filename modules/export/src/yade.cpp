#include "grainshape/export/yade.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/transforms.h"
#include "internal/prepare.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {

// Appending (not "(" + string) avoids GCC 12's false -Wrestrict warning (PR 105651).
std::string py_vec(const Eigen::Vector3d& v) {
  std::string s(1, '(');
  s += fmt(v(0));
  s += ", ";
  s += fmt(v(1));
  s += ", ";
  s += fmt(v(2));
  s += ')';
  return s;
}

std::string py_mat(const Eigen::Matrix3d& m) {
  std::string s = "(";
  for (int r = 0; r < 3; ++r) s += py_vec(m.row(r).transpose()) + (r < 2 ? ", " : "");
  return s + ")";
}

std::string py_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i]);
  return s + "]";
}

std::string header_comment(const ExportOptions& o, const std::string& what) {
  return "# grainshape export: " + what + "; length unit " + unit_symbol(o.output_unit) + ", density " +
         fmt(o.density) + " (mass per unit volume)\n";
}

} // namespace

ExportReport write_yade_text_clumps(const ClumpSet& clumps, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  ExportReport report;
  std::ostringstream o;
  o << header_comment(options, std::to_string(clumps.size()) + " clump(s) for yade.ymport.textClumps");
  o << "# x y z r clumpId\n";
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), false);
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      o << fmt(p.clump.centres(s, 0)) << ' ' << fmt(p.clump.centres(s, 1)) << ' ' << fmt(p.clump.centres(s, 2)) << ' '
        << fmt(p.clump.radii(s)) << ' ' << i << '\n';
    report.particles.push_back(p.info);
  }
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ClumpSet read_yade_text_clumps(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  ClumpSet out;
  long current = -1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty()) {
      if (i + 1 == lines.size() && lines[i].empty()) break; // the newline ending the last line
      throw IOError(path + ": line " + std::to_string(i + 1) + ": blank line (YADE's textClumps crashes on it)");
    }
    if (t[0][0] == '#') continue;
    if (t.size() != 5) throw IOError(path + ": line " + std::to_string(i + 1) + ": expected 'x y z r clumpId'");
    const long id = std::stol(t[4]);
    if (id < 0) throw IOError(path + ": line " + std::to_string(i + 1) + ": negative clump id");
    if (out.empty() || id != current) out.emplace_back();
    current = id;
    out.back().add(Eigen::Vector3d(internal::parse_double(t[0], path, i + 1), internal::parse_double(t[1], path, i + 1),
                                   internal::parse_double(t[2], path, i + 1)),
                   internal::parse_double(t[3], path, i + 1));
  }
  if (out.empty()) throw IOError(path + ": no spheres");
  return out;
}

ExportReport write_yade_clump_script(const ClumpSet& clumps, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (clumps.empty()) throw InvalidInputError(path + ": no clumps to write");
  ExportReport report;
  std::ostringstream o;
  o << header_comment(options, std::to_string(clumps.size()) + " clump template(s) for YADE (run: yade script.py)");
  o << "# Spheres are in each clump's principal frame (centroid at the origin, moments ascending along x, y, z).\n"
       "# 'rotation' and 'translation' map them back: x_original = rotation * x + translation.\n"
       "# volume, mass and inertia are those of the exact union of the spheres (not the sphere sum).\n"
       "from yade import utils\n"
       "from yade.wrapper import FrictMat\n"
       "try:\n    from yade.minieigenHP import Vector3, Matrix3\nexcept ImportError:\n    from minieigen import Vector3, Matrix3\n\n"
    << "grainshape_density = " << fmt(options.density) << "\n"
    << "grainshape_templates = [\n";
  for (std::size_t i = 0; i < clumps.size(); ++i) {
    const auto p = internal::prepare_clump(clumps[i], options, internal::item_name(options, i, clumps.size()), true);
    o << "    {'name': '" << p.info.name << "',\n     'spheres': [";
    for (Eigen::Index s = 0; s < p.clump.size(); ++s)
      o << (s ? ", " : "") << "(" << fmt(p.clump.centres(s, 0)) << ", " << fmt(p.clump.centres(s, 1)) << ", "
        << fmt(p.clump.centres(s, 2)) << ", " << fmt(p.clump.radii(s)) << ")";
    o << "],\n     'volume': " << fmt(p.info.volume) << ", 'mass': " << fmt(p.info.mass)
      << ", 'inertia': " << py_vec(p.info.principal_moments) << ",\n     'rotation': " << py_mat(p.info.pose.rotation)
      << ", 'translation': " << py_vec(p.info.pose.translation) << "},\n";
    report.particles.push_back(p.info);
  }
  o << "]\n\n"
       "def grainshape_add_clumps(material=None, place=True, exact=True):\n"
       "    \"\"\"Append every template as a clump; returns the clump ids. With exact, the clump's mass is the\n"
       "    union's and its inertia is the union's tensor about YADE's clump centre (the sphere-sum centroid,\n"
       "    parallel-axis shift) in YADE's clump axes; the diagonal is kept (YADE stores no products).\"\"\"\n"
       "    if material is None:\n"
       "        material = O.materials.append(FrictMat(density=grainshape_density, label='grainshape'))\n"
       "    ids = []\n"
       "    for t in grainshape_templates:\n"
       "        R = Matrix3(*[v for row in t['rotation'] for v in row]) if place else Matrix3.Identity\n"
       "        c = Vector3(*t['translation']) if place else Vector3.Zero\n"
       "        spheres = [utils.sphere(R * Vector3(x, y, z) + c, r, material=material) for (x, y, z, r) in t['spheres']]\n"
       "        cid, _ = O.bodies.appendClumped(spheres, discretization=0)\n"
       "        if exact:\n"
       "            b = O.bodies[cid]\n"
       "            m = t['mass']\n"
       "            I = t['inertia']\n"
       "            J = R * Matrix3(I[0], 0, 0, 0, I[1], 0, 0, 0, I[2]) * R.transpose()\n"
       "            d = b.state.pos - c\n"
       "            for i in range(3):\n"
       "                for j in range(3):\n"
       "                    J[i, j] = J[i, j] + m * ((d.dot(d) if i == j else 0.0) - d[i] * d[j])\n"
       "            Q = b.state.ori.toRotationMatrix()\n"
       "            Jl = Q.transpose() * J * Q\n"
       "            b.state.mass = m\n"
       "            b.state.inertia = Vector3(Jl[0, 0], Jl[1, 1], Jl[2, 2])\n"
       "        ids.append(cid)\n"
       "    return ids\n\n"
       "if 'GRAINSHAPE_NO_AUTO' not in globals():\n"
       "    grainshape_clump_ids = grainshape_add_clumps()\n";
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ExportReport write_yade_polyhedra(const ParticleSet& particles, const std::string& path, const ExportOptions& options) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  ExportReport report;
  std::ostringstream o;
  o << header_comment(options, std::to_string(particles.size()) + " polyhedra for yade.ymport.textPolyhedra");
  o << "# each: 'id nVertices nFaces', vertices 'x y z', faces as 0-based vertex ids (counter-clockwise from outside)\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto p = internal::prepare_convex(particles[i].mesh, options, internal::item_name(options, i, particles.size()), false, report.warnings);
    const internal::ConvexPolytope P = internal::convex_polytope(p.mesh);
    o << i << ' ' << P.V.rows() << ' ' << P.faces.size() << '\n';
    for (Eigen::Index v = 0; v < P.V.rows(); ++v) o << fmt(P.V(v, 0)) << ' ' << fmt(P.V(v, 1)) << ' ' << fmt(P.V(v, 2)) << '\n';
    for (const auto& f : P.faces) {
      for (std::size_t k = 0; k < f.size(); ++k) o << (k ? " " : "") << f[k];
      o << '\n';
    }
    auto info = p.info;
    info.elements = P.V.rows();
    report.particles.push_back(info);
  }
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

ParticleSet read_yade_polyhedra(const std::string& path) {
  const auto lines = internal::split_lines(internal::read_text(path));
  ParticleSet out;
  std::size_t i = 0;
  auto at = [&](std::size_t k) { return path + ": line " + std::to_string(k + 1) + ": "; };
  while (i < lines.size()) {
    const auto t = internal::tokens(lines[i]);
    if (t.empty()) {
      if (i + 1 == lines.size()) break;
      throw IOError(at(i) + "blank line (YADE's textPolyhedra crashes on it)");
    }
    if (t[0][0] == '#') {
      ++i;
      continue;
    }
    if (t.size() != 3) throw IOError(at(i) + "expected 'id nVertices nFaces'");
    const long nv = std::stol(t[1]), nf = std::stol(t[2]);
    Particle part;
    part.source = path;
    part.name = "polyhedron " + t[0];
    part.mesh.V.resize(nv, 3);
    std::vector<std::array<int, 3>> tris;
    for (long v = 0; v < nv; ++v) {
      if (++i >= lines.size()) throw IOError(path + ": truncated vertex list");
      const auto c = internal::tokens(lines[i]);
      if (c.size() != 3) throw IOError(at(i) + "expected 'x y z'");
      for (int k = 0; k < 3; ++k) part.mesh.V(v, k) = internal::parse_double(c[k], path, i + 1);
    }
    for (long f = 0; f < nf; ++f) {
      if (++i >= lines.size()) throw IOError(path + ": truncated face list");
      const auto c = internal::tokens(lines[i]);
      if (c.size() < 3) throw IOError(at(i) + "a face needs at least 3 vertex ids");
      std::vector<int> ids;
      for (const auto& s : c) {
        const long id = std::stol(s);
        if (id < 0 || id >= nv) throw IOError(at(i) + "vertex id " + s + " out of range");
        ids.push_back(static_cast<int>(id));
      }
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});
    }
    part.mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (std::size_t k = 0; k < tris.size(); ++k) part.mesh.F.row(static_cast<Eigen::Index>(k)) << tris[k][0], tris[k][1], tris[k][2];
    out.push_back(std::move(part));
    ++i;
  }
  if (out.empty()) throw IOError(path + ": no polyhedra");
  return out;
}

namespace {

ExportReport write_potential(const ParticleSet& particles, const std::string& path, const ExportOptions& options,
                             const PotentialShapeOptions& shape, bool block) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError(path + ": no particles to write");
  if (!(shape.r_fraction > 0 && shape.r_fraction < 1))
    throw InvalidInputError("potential shape: r_fraction must be in (0, 1)");
  if (!block && !(shape.k >= 0 && shape.k < 1)) throw InvalidInputError("potential particle: k must be in [0, 1)");
  if (!block && !(shape.R_factor >= 1)) throw InvalidInputError("potential particle: R_factor must be >= 1");
  ExportReport report;
  std::ostringstream o;
  const char* cls = block ? "PotentialBlock" : "PotentialParticle";
  o << header_comment(options, std::to_string(particles.size()) + std::string(" ") + cls + " bodies for YADE");
  o << "# Planes a*x + b*y + c*z = d + r in each particle's principal frame (unit outward normals a, b, c;\n"
       "# d = plane distance - r). volume and inertia: the exact polyhedron (our divergence-theorem values).\n"
       "# pose: x_original = rotation * x + translation.\n"
       "from yade import utils\n"
       "from yade.wrapper import Body, FrictMat, " << cls << "\n"
       "try:\n    from yade.minieigenHP import Vector3, Matrix3, Quaternion\nexcept ImportError:\n    from minieigen import Vector3, Matrix3, Quaternion\n\n"
    << "grainshape_density = " << fmt(options.density) << "\n"
    << "grainshape_shapes = [\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto p = internal::prepare_convex(particles[i].mesh, options, internal::item_name(options, i, particles.size()), true, report.warnings);
    const internal::ConvexPolytope P = internal::convex_polytope(p.mesh);
    double hmin = INFINITY, circ = 0;
    for (double h : P.offsets) hmin = std::min(hmin, h);
    for (Eigen::Index v = 0; v < P.V.rows(); ++v) circ = std::max(circ, P.V.row(v).norm());
    if (!(hmin > 0)) throw TopologyError(p.info.name + ": centroid not strictly inside the particle");
    const double r = shape.r_fraction * hmin;
    std::vector<double> a, b, c, d;
    for (std::size_t f = 0; f < P.normals.size(); ++f) {
      a.push_back(P.normals[f](0));
      b.push_back(P.normals[f](1));
      c.push_back(P.normals[f](2));
      d.push_back(P.offsets[f] - r);
    }
    const double R = block ? circ : shape.R_factor * circ;
    o << "    {'name': '" << p.info.name << "', 'a': " << py_list(a) << ",\n     'b': " << py_list(b)
      << ",\n     'c': " << py_list(c) << ",\n     'd': " << py_list(d) << ",\n     'r': " << fmt(r)
      << ", 'R': " << fmt(R) << ", 'k': " << fmt(block ? 0.0 : shape.k) << ", 'volume': " << fmt(p.info.volume)
      << ", 'mass': " << fmt(p.info.mass) << ", 'inertia': " << py_vec(p.info.principal_moments)
      << ",\n     'rotation': " << py_mat(p.info.pose.rotation) << ", 'translation': " << py_vec(p.info.pose.translation)
      << ",\n     'halfsize': " << fmt(circ) << "},\n";
    auto info = p.info;
    info.elements = static_cast<Eigen::Index>(P.faces.size());
    report.particles.push_back(info);
  }
  o << "]\n\n"
       "def grainshape_add_bodies(material=None, place=True):\n"
       "    if material is None:\n"
       "        material = O.materials.append(FrictMat(density=grainshape_density, label='grainshape'))\n"
       "    ids = []\n"
       "    for s in grainshape_shapes:\n"
       "        b = Body()\n"
       "        h = s['halfsize']\n"
       "        b.shape = " << cls << "(k=s['k'], r=s['r'], R=s['R'], a=s['a'], b=s['b'], c=s['c'], d=s['d'],\n"
       "            isBoundary=False, color=[0.7, 0.6, 0.5], AabbMinMax=True,\n"
       "            minAabb=Vector3(h, h, h), maxAabb=Vector3(h, h, h), minAabbRotated=Vector3(h, h, h),\n"
       "            maxAabbRotated=Vector3(h, h, h), fixedNormal=False)\n"
       "        # _commonBodySetup takes the geometric inertia (per unit density) and multiplies it by the\n"
       "        # material's density, as it does the volume.\n"
       "        geometric = Vector3(*[v / grainshape_density for v in s['inertia']])\n"
       "        utils._commonBodySetup(b, s['volume'], geometric, material=material,\n"
       "                               pos=Vector3(*s['translation']) if place else Vector3.Zero, fixed=False)\n"
       "        if place:\n"
       "            b.state.ori = Quaternion(Matrix3(*[v for row in s['rotation'] for v in row]))\n"
       "        ids.append(O.bodies.append(b))\n"
       "    return ids\n\n"
       "if 'GRAINSHAPE_NO_AUTO' not in globals():\n"
       "    grainshape_body_ids = grainshape_add_bodies()\n";
  internal::write_text(path, o.str());
  report.files.push_back(path);
  return report;
}

std::vector<double> parse_py_list(const std::string& s, const std::string& path) {
  std::vector<double> v;
  for (const auto& t : internal::tokens(s, true)) v.push_back(internal::parse_double(t, path, 0));
  return v;
}

// The text between `'key': ` and the next delimiter that closes the value.
std::string value_after(const std::string& entry, const std::string& key, const std::string& path) {
  const std::string k = "'" + key + "': ";
  const auto p = entry.find(k);
  if (p == std::string::npos) throw IOError(path + ": entry without '" + key + "'");
  std::size_t b = p + k.size();
  if (entry[b] == '[' || entry[b] == '(') {
    int depth = 0;
    std::size_t e = b;
    for (; e < entry.size(); ++e) {
      if (entry[e] == '[' || entry[e] == '(') ++depth;
      if (entry[e] == ']' || entry[e] == ')') {
        if (--depth == 0) break;
      }
    }
    std::string inner = entry.substr(b, e - b + 1);
    for (char& c : inner)
      if (c == '[' || c == ']' || c == '(' || c == ')') c = ' ';
    return inner;
  }
  const auto e = entry.find_first_of(",}", b);
  return entry.substr(b, e - b);
}

} // namespace

ExportReport write_yade_potential_blocks(const ParticleSet& particles, const std::string& path,
                                         const ExportOptions& options, const PotentialShapeOptions& shape) {
  return write_potential(particles, path, options, shape, true);
}

ExportReport write_yade_potential_particles(const ParticleSet& particles, const std::string& path,
                                            const ExportOptions& options, const PotentialShapeOptions& shape) {
  return write_potential(particles, path, options, shape, false);
}

std::vector<PotentialShape> read_yade_potential_script(const std::string& path) {
  const std::string text = internal::read_text(path);
  const auto begin = text.find("grainshape_shapes = [");
  if (begin == std::string::npos) throw IOError(path + ": no grainshape_shapes list");
  std::vector<PotentialShape> out;
  std::size_t p = begin;
  while ((p = text.find("{'name': '", p)) != std::string::npos) {
    const auto e = text.find('}', p);
    const std::string entry = text.substr(p, e - p + 1);
    PotentialShape s;
    const auto n0 = p + 10;
    s.name = text.substr(n0, text.find('\'', n0) - n0);
    s.a = parse_py_list(value_after(entry, "a", path), path);
    s.b = parse_py_list(value_after(entry, "b", path), path);
    s.c = parse_py_list(value_after(entry, "c", path), path);
    s.d = parse_py_list(value_after(entry, "d", path), path);
    s.r = internal::parse_double(internal::tokens(value_after(entry, "r", path))[0], path, 0);
    s.R = internal::parse_double(internal::tokens(value_after(entry, "R", path))[0], path, 0);
    s.k = internal::parse_double(internal::tokens(value_after(entry, "k", path))[0], path, 0);
    s.volume = internal::parse_double(internal::tokens(value_after(entry, "volume", path))[0], path, 0);
    s.mass = internal::parse_double(internal::tokens(value_after(entry, "mass", path))[0], path, 0);
    const auto I = parse_py_list(value_after(entry, "inertia", path), path);
    if (I.size() != 3 || s.a.size() != s.b.size() || s.a.size() != s.c.size() || s.a.size() != s.d.size())
      throw IOError(path + ": malformed entry '" + s.name + "'");
    s.principal_moments = Eigen::Vector3d(I[0], I[1], I[2]);
    out.push_back(std::move(s));
    p = e;
  }
  if (out.empty()) throw IOError(path + ": no shapes");
  return out;
}

} // namespace grainshape
