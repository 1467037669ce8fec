// Wavefront OBJ reader (v, vn, f with v/vt/vn forms and negative indices, o/g groups, '\' line
// continuation) and writer.
#include "internal/io_detail.h"

#include <map>

namespace grainshape::io_detail {

namespace {

struct Corner {
  std::int64_t v = -1;
  std::int64_t n = -1; ///< -1 when the corner has no normal
};

} // namespace

ParticleSet read_obj(const std::string& path, std::string_view data, const ReadOptions& options, bool split_groups) {
  {
    // Text OBJ never holds control bytes; without this check binary junk would read as "no triangles".
    std::size_t control = 0;
    const auto head = data.substr(0, 4096);
    for (unsigned char c : head)
      if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
    if (control > head.size() / 100)
      fail(path, "not a text OBJ file: " + std::to_string(control) + " of the first " + std::to_string(head.size()) +
                     " bytes are binary control characters");
  }
  LineReader lines(data);
  std::string_view line;
  std::string joined; // a logical line made of physical lines that end with '\'
  std::size_t line_number = 0;
  std::size_t texcoords = 0;                       // vt entries
  std::size_t dangling_normals = 0, dangling_texcoords = 0, first_dangling_line = 0;
  RawMesh all;
  std::vector<double> normals;                 // vn entries
  std::vector<std::int64_t> normal_of_vertex;  // vn index per v, -1 unknown
  bool normals_consistent = true;
  std::vector<std::string> group_names{""};
  std::map<std::string, std::size_t> group_index{{"", 0}};
  std::vector<std::vector<std::array<std::int64_t, 3>>> group_faces(1);
  std::size_t current = 0;
  std::vector<Corner> corners;

  const auto where = [&] { return "OBJ line " + std::to_string(line_number) + ": "; };
  const auto continues = [](std::string_view l) {
    while (!l.empty() && (l.back() == ' ' || l.back() == '\t')) l.remove_suffix(1);
    return !l.empty() && l.back() == '\\';
  };
  while (lines.next(line)) {
    line_number = lines.line_number();
    if (continues(line)) {
      // A trailing backslash joins the next line (LineReader has already dropped a CR before the LF).
      joined.clear();
      std::string_view part = line;
      for (;;) {
        const bool more = continues(part);
        if (more) {
          part = part.substr(0, part.rfind('\\'));
          joined.append(part);
          joined += ' ';
        } else {
          joined.append(part);
        }
        if (!more || !lines.next(part)) break;
      }
      line = joined;
    }
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto tokens = split(line);
    if (tokens.empty()) continue;
    const auto key = tokens[0];
    if (key == "v" || key == "vn") {
      if (tokens.size() < 4)
        fail(path, where() + "'" + std::string(key) + "' needs 3 coordinates, found " + std::to_string(tokens.size() - 1));
      double p[3];
      for (int k = 0; k < 3; ++k)
        if (!parse_double(tokens[static_cast<std::size_t>(k) + 1], p[k]))
          fail(path, where() + "malformed number " + quote(tokens[static_cast<std::size_t>(k) + 1]));
      if (key == "v") {
        all.V.insert(all.V.end(), p, p + 3);
        normal_of_vertex.push_back(-1);
      } else {
        normals.insert(normals.end(), p, p + 3);
      }
    } else if (key == "vt") {
      ++texcoords;
    } else if (key == "f") {
      if (tokens.size() < 4)
        fail(path, where() + "face has " + std::to_string(tokens.size() - 1) + " vertices, needs at least 3");
      corners.clear();
      const auto nv = static_cast<std::int64_t>(all.V.size() / 3);
      const auto nn = static_cast<std::int64_t>(normals.size() / 3);
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        const auto tok = tokens[i];
        const auto s1 = tok.find('/');
        const auto vtext = tok.substr(0, s1);
        Corner c;
        std::int64_t idx = 0;
        if (!parse_int(vtext, idx)) fail(path, where() + "malformed face index " + quote(tok));
        if (idx == 0) fail(path, where() + "face index 0 is invalid (OBJ indices start at 1)");
        c.v = idx > 0 ? idx - 1 : nv + idx;
        if (c.v < 0 || c.v >= nv)
          fail(path, where() + "face index " + std::to_string(idx) + " out of range (" + std::to_string(nv) +
                         " vertices defined so far)");
        if (s1 != std::string_view::npos) {
          const auto rest = tok.substr(s1 + 1);
          const auto s2 = rest.find('/');
          const auto ttext = rest.substr(0, s2);
          if (!ttext.empty()) {
            std::int64_t t = 0;
            if (!parse_int(ttext, t) || t == 0) fail(path, where() + "malformed texture coordinate index in " + quote(tok));
            const auto ti = t > 0 ? t - 1 : static_cast<std::int64_t>(texcoords) + t;
            if (ti < 0 || ti >= static_cast<std::int64_t>(texcoords)) {
              // Exporters write v/vt/vn triples without the vt or vn lines: the positions still stand.
              if (dangling_normals + dangling_texcoords == 0) first_dangling_line = line_number;
              ++dangling_texcoords;
            }
          }
          if (s2 != std::string_view::npos && s2 + 1 < rest.size()) {
            std::int64_t n = 0;
            if (!parse_int(rest.substr(s2 + 1), n) || n == 0) fail(path, where() + "malformed normal index in " + quote(tok));
            c.n = n > 0 ? n - 1 : nn + n;
            if (c.n < 0 || c.n >= nn) {
              if (dangling_normals + dangling_texcoords == 0) first_dangling_line = line_number;
              ++dangling_normals;
              c.n = -1;
            }
          }
        }
        corners.push_back(c);
      }
      std::vector<std::int64_t> ids(corners.size());
      for (std::size_t i = 0; i < corners.size(); ++i) {
        ids[i] = corners[i].v;
        auto& known = normal_of_vertex[static_cast<std::size_t>(corners[i].v)];
        if (corners[i].n < 0) {
          normals_consistent = false;
        } else if (known < 0) {
          known = corners[i].n;
        } else if (known != corners[i].n) {
          const double* a = &normals[3 * static_cast<std::size_t>(known)];
          const double* b = &normals[3 * static_cast<std::size_t>(corners[i].n)];
          if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) normals_consistent = false;
        }
      }
      RawMesh fan;
      add_fan(fan, ids.data(), ids.size());
      auto& faces = group_faces[current];
      faces.insert(faces.end(), fan.F.begin(), fan.F.end());
    } else if (key == "o" || key == "g") {
      std::string name(trim(line.substr(line.find(key) + key.size())));
      auto [it, inserted] = group_index.emplace(name, group_names.size());
      if (inserted) {
        group_names.push_back(name);
        group_faces.emplace_back();
      }
      current = it->second;
    }
    // vt, s, usemtl, mtllib, l, p and the rest carry nothing we keep.
  }

  if (dangling_normals + dangling_texcoords > 0) {
    std::string what;
    if (dangling_normals > 0) what = std::to_string(dangling_normals) + " face corners refer to normals (vn) never defined";
    if (dangling_texcoords > 0)
      what += (what.empty() ? "" : ", ") + std::to_string(dangling_texcoords) +
              " face corners refer to texture coordinates (vt) never defined";
    warn(options, path, "OBJ: " + what + " (first on line " + std::to_string(first_dangling_line) +
                            "); positions read, those references ignored");
  }

  if (options.keep_normals && normals_consistent && !normals.empty()) {
    bool complete = true;
    for (auto n : normal_of_vertex) complete = complete && n >= 0;
    if (complete) {
      all.N.reserve(all.V.size());
      for (auto n : normal_of_vertex)
        all.N.insert(all.N.end(), &normals[3 * static_cast<std::size_t>(n)], &normals[3 * static_cast<std::size_t>(n)] + 3);
    }
  }

  std::size_t non_empty = 0;
  for (const auto& g : group_faces) non_empty += g.empty() ? 0 : 1;
  if (non_empty == 0)
    fail(path, "no triangles in file (" + std::to_string(all.V.size() / 3) + " vertices, 0 faces)");

  ParticleSet set;
  if (!split_groups || non_empty == 1) {
    for (std::size_t g = 0; g < group_faces.size(); ++g) {
      all.F.insert(all.F.end(), group_faces[g].begin(), group_faces[g].end());
      if (!group_faces[g].empty()) all.name = group_names[g];
    }
    if (non_empty > 1) all.name.clear();
    Particle p;
    p.name = all.name;
    p.mesh = finalize(path, std::move(all), options);
    set.push_back(std::move(p));
    return set;
  }
  for (std::size_t g = 0; g < group_faces.size(); ++g) {
    if (group_faces[g].empty()) continue;
    all.F = std::move(group_faces[g]);
    RawMesh part = compact(all);
    Particle p;
    p.name = group_names[g];
    p.mesh = finalize(path, std::move(part), options);
    set.push_back(std::move(p));
  }
  return set;
}

void write_obj(const std::string& path, const Mesh& mesh, bool normals) {
  std::string out = "# written by grainshape: " + std::to_string(mesh.V.rows()) + " vertices, " +
                    std::to_string(mesh.F.rows()) + " triangles\n";
  out.reserve(out.size() + static_cast<std::size_t>(mesh.V.rows()) * (normals ? 140 : 70) +
              static_cast<std::size_t>(mesh.F.rows()) * 30);
  const auto row = [&](const char* key, const Vertices& M, Eigen::Index i) {
    out += key;
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_double(out, M(i, k));
    }
    out += '\n';
  };
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) row("v", mesh.V, i);
  if (normals)
    for (Eigen::Index i = 0; i < mesh.N.rows(); ++i) row("vn", mesh.N, i);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_int(out, mesh.F(f, k) + 1);
      if (normals) {
        out += "//";
        append_int(out, mesh.F(f, k) + 1);
      }
    }
    out += '\n';
  }
  write_file(path, out);
}

} // namespace grainshape::io_detail
