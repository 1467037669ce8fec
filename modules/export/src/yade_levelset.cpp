#include "grainshape/export/yade_levelset.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/core/mass_properties.h"
#include "internal/prepare.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace grainshape {

using internal::fmt;

namespace {

// Kawamoto et al. 2016, eq. 3 (middle part), as YADE's LevelSet::smearedHeaviside.
double smeared_heaviside(double x) { return 0.5 * (1 + x + std::sin(std::numbers::pi * x) / std::numbers::pi); }

// Weight of the voxel whose lowest corner has value phi (YADE's LevelSet::init).
double voxel_weight(double phi, double phi_ref) {
  if (std::abs(phi) < phi_ref) return smeared_heaviside(-phi / phi_ref);
  if (phi < 0) return 1;
  return 0;
}

const char* const loader_script = R"PY(import os
from yade import utils
from yade.wrapper import FrictMat, RegularGrid
try:
    from yade.minieigenHP import Vector3, Vector3i, Matrix3, Quaternion
except ImportError:
    from minieigen import Vector3, Vector3i, Matrix3, Quaternion


def grainshape_read_levelsets(path):
    """The grains of a grainshape .lsgrid file: dicts with the grid (RegularGrid arguments and the
    distance field as YADE's nested list distField[i][j][k]) and the mesh's mass properties."""
    grains, g, vals = [], None, None
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t or t[0].startswith('#'):
                continue
            if vals is not None:
                if t[0] == 'end':
                    nx, ny, nz = g['size']
                    if len(vals) != nx * ny * nz:
                        raise ValueError('%s: grain %s has %d values, expected %d' % (path, g['name'], len(vals), nx * ny * nz))
                    g['distField'] = [[vals[(i * ny + j) * nz:(i * ny + j + 1) * nz] for j in range(ny)] for i in range(nx)]
                    grains.append(g)
                    g, vals = None, None
                else:
                    vals.extend(float(x) for x in t)
            elif t[0] == 'grain':
                g = {'name': t[1]}
            elif t[0] == 'values':
                vals = []
            elif t[0] in ('size', 'surface_nodes', 'nodes_path'):
                g[t[0]] = [int(x) for x in t[1:]] if t[0] == 'size' else int(t[1])
            else:
                v = [float(x) for x in t[1:]]
                g[t[0]] = v if len(v) > 1 else v[0]
    return grains


def _grainshape_path(name):
    try:
        d = os.path.dirname(os.path.abspath(__file__))
        if os.path.exists(os.path.join(d, name)):
            return os.path.join(d, name)
    except NameError:
        pass
    return name


grainshape_levelsets = grainshape_read_levelsets(_grainshape_path(grainshape_grid_file))


def grainshape_add_levelsets(material=None, place=True, exact=True):
    """Append every grain as a LevelSet body (utils.levelSetBody); returns the body ids. With place, at
    its original pose (x_original = rotation * x + translation), otherwise at the origin in its principal
    frame. With exact, the body's mass and principal inertia are the mesh's instead of YADE's voxel
    integration of the grid."""
    if material is None:
        material = O.materials.append(FrictMat(density=grainshape_density, label='grainshape'))
    ids = []
    for t in grainshape_levelsets:
        grid = RegularGrid(min=Vector3(*t['origin']), spacing=t['spacing'], nGP=Vector3i(*t['size']))
        R = Matrix3(*t['rotation']) if place else Matrix3.Identity
        c = Vector3(*t['translation']) if place else Vector3.Zero
        b = utils.levelSetBody(grid=grid, distField=t['distField'], nSurfNodes=t['surface_nodes'],
                               nodesPath=t['nodes_path'], smearCoeff=t['smear_coeff'], center=c,
                               orientation=Quaternion(R), material=material)
        if exact:
            b.state.mass = t['mass']
            b.state.inertia = Vector3(*t['inertia'])
        ids.append(O.bodies.append(b))
    return ids


if 'GRAINSHAPE_NO_AUTO' not in globals():
    grainshape_levelset_ids = grainshape_add_levelsets()
)PY";

std::string filename_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string python_string(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\\' || ch == '\'') out += '\\';
    out += ch;
  }
  return out + "'";
}

} // namespace

LevelSetGridProperties yade_levelset_grid_properties(const SignedDistanceGrid& g, double smear_coeff) {
  if (g.size[0] < 2 || g.size[1] < 2 || g.size[2] < 2 ||
      g.values.size() != static_cast<std::size_t>(g.size[0]) * g.size[1] * g.size[2])
    throw InvalidInputError(
        "yade_levelset_grid_properties: the grid needs at least 2 points per axis and one value per point");
  const double h = g.spacing;
  const double cell = h * h * h;
  const double phi_ref = smear_coeff != 0 ? std::sqrt(0.75) * h / smear_coeff : 0.0;
  LevelSetGridProperties p;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (int i = 0; i + 1 < g.size[0]; ++i)
    for (int j = 0; j + 1 < g.size[1]; ++j)
      for (int k = 0; k + 1 < g.size[2]; ++k) {
        const double w = voxel_weight(g.value(i, j, k), phi_ref) * cell;
        if (w <= 0) continue;
        p.volume += w;
        first += w * (g.point(i, j, k) + Eigen::Vector3d::Constant(h / 2));
      }
  if (!(p.volume > 0)) throw InvalidInputError("yade_levelset_grid_properties: no voxel is inside the level set");
  p.centroid = first / p.volume;
  for (int i = 0; i + 1 < g.size[0]; ++i)
    for (int j = 0; j + 1 < g.size[1]; ++j)
      for (int k = 0; k + 1 < g.size[2]; ++k) {
        const double w = voxel_weight(g.value(i, j, k), phi_ref) * cell;
        if (w <= 0) continue;
        const Eigen::Vector3d r = g.point(i, j, k) + Eigen::Vector3d::Constant(h / 2) - p.centroid;
        p.inertia += w * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
      }
  return p;
}

std::vector<YadeLevelSetGrain> yade_levelset_grains(const ParticleSet& particles, const ExportOptions& options,
                                                    const YadeLevelSetOptions& ls, std::vector<std::string>* warnings) {
  validate_export_options(options);
  if (particles.empty()) throw InvalidInputError("yade-levelset: no particles to write");
  if (ls.nodes_path != 1 && ls.nodes_path != 2)
    throw InvalidInputError("yade-levelset: nodes_path must be 1 (rectangular) or 2 (spiral), got " +
                            std::to_string(ls.nodes_path));
  if (ls.surface_nodes < 0 || (ls.surface_nodes > 0 && ls.surface_nodes < 3))
    throw InvalidInputError("yade-levelset: surface_nodes must be 0 (automatic) or at least 3, got " +
                            std::to_string(ls.surface_nodes));
  if (!std::isfinite(ls.smear_coeff)) throw InvalidInputError("yade-levelset: smear_coeff is not finite");
  std::vector<YadeLevelSetGrain> out;
  for (std::size_t n = 0; n < particles.size(); ++n) {
    const auto p =
        internal::prepare_mesh(particles[n].mesh, options, internal::item_name(options, n, particles.size()), true);
    YadeLevelSetGrain g;
    g.name = p.info.name;
    g.grid = signed_distance_grid(p.mesh, ls.grid);
    g.nodes_path = ls.nodes_path;
    g.smear_coeff = ls.smear_coeff;
    g.surface_nodes = ls.surface_nodes;
    if (g.surface_nodes == 0) {
      const double a = p.props.surface_area / (g.grid.spacing * g.grid.spacing);
      g.surface_nodes = static_cast<int>(std::max(102.0, std::ceil(a)));
      if (ls.nodes_path == 1) { // k² + 2 with k² ≥ the wanted count
        const int k = static_cast<int>(std::ceil(std::sqrt(g.surface_nodes - 2.0)));
        g.surface_nodes = k * k + 2;
      }
    } else if (ls.nodes_path == 1) {
      const int k = static_cast<int>(std::lround(std::sqrt(g.surface_nodes - 2.0)));
      if (k * k + 2 != g.surface_nodes)
        throw InvalidInputError("yade-levelset: with nodes_path 1 YADE needs surface_nodes = k² + 2, got " +
                                std::to_string(g.surface_nodes));
    }
    g.volume = p.info.volume;
    g.mass = p.info.mass;
    g.principal_moments = p.info.principal_moments;
    g.pose = p.info.pose;
    if (warnings && interpolate(g.grid, Eigen::Vector3d::Zero()) >= 0)
      warnings->push_back(g.name + ": the centroid is outside the grain; YADE ray-traces the surface nodes from it, "
                                   "so parts of the surface may get no node");
    out.push_back(std::move(g));
  }
  return out;
}

std::string yade_levelset_grid_path(const std::string& script_path) {
  const std::string suffix = ".py";
  if (script_path.size() > suffix.size() &&
      script_path.compare(script_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return script_path.substr(0, script_path.size() - suffix.size()) + ".lsgrid";
  return script_path + ".lsgrid";
}

ExportReport write_yade_levelset(const ParticleSet& particles, const std::string& path, const ExportOptions& options,
                                 const YadeLevelSetOptions& levelset) {
  ExportReport report;
  const auto grains = yade_levelset_grains(particles, options, levelset, &report.warnings);
  const std::string grid_path = yade_levelset_grid_path(path);
  std::ostringstream gf;
  gf << "# grainshape export: " << grains.size() << " level-set grain(s) for YADE LevelSet (LS-DEM); length unit "
     << unit_symbol(options.output_unit) << ", density " << fmt(options.density) << "\n"
     << "# per grain: header lines, 'values', the signed distances (negative inside) at origin + spacing*(i,j,k)\n"
     << "# with i slowest and k fastest, 'end'. volume, mass and inertia (principal, ascending) are the mesh's;\n"
     << "# x_original = rotation * x + translation (rotation row by row).\n";
  for (const auto& g : grains) {
    gf << "grain " << g.name << "\nsize " << g.grid.size[0] << ' ' << g.grid.size[1] << ' ' << g.grid.size[2]
       << "\norigin " << fmt(g.grid.origin(0)) << ' ' << fmt(g.grid.origin(1)) << ' ' << fmt(g.grid.origin(2))
       << "\nspacing " << fmt(g.grid.spacing) << "\nsurface_nodes " << g.surface_nodes << "\nnodes_path "
       << g.nodes_path << "\nsmear_coeff " << fmt(g.smear_coeff) << "\nvolume " << fmt(g.volume) << "\nmass "
       << fmt(g.mass) << "\ninertia " << fmt(g.principal_moments(0)) << ' ' << fmt(g.principal_moments(1)) << ' '
       << fmt(g.principal_moments(2)) << "\nrotation";
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) gf << ' ' << fmt(g.pose.rotation(r, c));
    gf << "\ntranslation " << fmt(g.pose.translation(0)) << ' ' << fmt(g.pose.translation(1)) << ' '
       << fmt(g.pose.translation(2)) << "\nvalues\n";
    for (std::size_t v = 0; v < g.grid.values.size(); ++v)
      gf << fmt(g.grid.values[v]) << ((v % 8 == 7 || v + 1 == g.grid.values.size()) ? '\n' : ' ');
    gf << "end\n";
    ExportedParticle info;
    info.name = g.name;
    info.pose = g.pose;
    info.volume = g.volume;
    info.mass = g.mass;
    info.principal_moments = g.principal_moments;
    info.elements = static_cast<Eigen::Index>(g.grid.values.size());
    report.particles.push_back(info);
  }
  std::ostringstream o;
  o << "# grainshape export: " << grains.size() << " level-set grain(s) for YADE LevelSet (LS-DEM; run: yade "
    << filename_of(path) << ")\n# length unit " << unit_symbol(options.output_unit) << ", density "
    << fmt(options.density) << "; the grids are in " << filename_of(grid_path)
    << " (next to this script, or in the working directory)\n"
    << "grainshape_density = " << fmt(options.density) << "\n"
    << "grainshape_grid_file = " << python_string(filename_of(grid_path)) << "\n"
    << loader_script;
  internal::write_text(grid_path, gf.str());
  internal::write_text(path, o.str());
  report.files.push_back(path);
  report.files.push_back(grid_path);
  return report;
}

std::vector<YadeLevelSetGrain> read_yade_levelset(const std::string& script_path) {
  const std::string path = yade_levelset_grid_path(script_path);
  const auto lines = internal::split_lines(internal::read_text(path));
  std::vector<YadeLevelSetGrain> out;
  YadeLevelSetGrain g;
  bool in_grain = false, in_values = false;
  auto at = [&](std::size_t k) { return path + ": line " + std::to_string(k + 1) + ": "; };
  auto need = [&](const std::vector<std::string>& t, std::size_t n, std::size_t k) {
    if (t.size() != n + 1) throw IOError(at(k) + "'" + t[0] + "' needs " + std::to_string(n) + " value(s)");
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto t = internal::tokens(lines[k]);
    if (t.empty() || t[0][0] == '#') continue;
    if (in_values) {
      if (t[0] == "end") {
        const std::size_t n = static_cast<std::size_t>(g.grid.size[0]) * g.grid.size[1] * g.grid.size[2];
        if (g.grid.values.size() != n)
          throw IOError(at(k) + "grain " + g.name + " has " + std::to_string(g.grid.values.size()) +
                        " values, expected " + std::to_string(n));
        out.push_back(g);
        in_grain = in_values = false;
        continue;
      }
      for (const auto& s : t) g.grid.values.push_back(internal::parse_double(s, path, k + 1));
      continue;
    }
    if (t[0] == "grain") {
      need(t, 1, k);
      g = YadeLevelSetGrain{};
      g.name = t[1];
      in_grain = true;
      continue;
    }
    if (!in_grain) throw IOError(at(k) + "expected 'grain NAME'");
    auto num = [&](std::size_t i) { return internal::parse_double(t[i], path, k + 1); };
    if (t[0] == "size") {
      need(t, 3, k);
      for (int a = 0; a < 3; ++a) g.grid.size[a] = static_cast<int>(num(a + 1));
    } else if (t[0] == "origin") {
      need(t, 3, k);
      g.grid.origin = Eigen::Vector3d(num(1), num(2), num(3));
    } else if (t[0] == "spacing") {
      need(t, 1, k);
      g.grid.spacing = num(1);
    } else if (t[0] == "surface_nodes") {
      need(t, 1, k);
      g.surface_nodes = static_cast<int>(num(1));
    } else if (t[0] == "nodes_path") {
      need(t, 1, k);
      g.nodes_path = static_cast<int>(num(1));
    } else if (t[0] == "smear_coeff") {
      need(t, 1, k);
      g.smear_coeff = num(1);
    } else if (t[0] == "volume") {
      need(t, 1, k);
      g.volume = num(1);
    } else if (t[0] == "mass") {
      need(t, 1, k);
      g.mass = num(1);
    } else if (t[0] == "inertia") {
      need(t, 3, k);
      g.principal_moments = Eigen::Vector3d(num(1), num(2), num(3));
    } else if (t[0] == "rotation") {
      need(t, 9, k);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) g.pose.rotation(r, c) = num(1 + 3 * r + c);
    } else if (t[0] == "translation") {
      need(t, 3, k);
      g.pose.translation = Eigen::Vector3d(num(1), num(2), num(3));
    } else if (t[0] == "values") {
      in_values = true;
    } else {
      throw IOError(at(k) + "unknown key '" + t[0] + "'");
    }
  }
  if (in_grain) throw IOError(path + ": grain " + g.name + " is not closed by 'end'");
  return out;
}

} // namespace grainshape
