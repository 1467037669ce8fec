// 3MF reader: the core geometry (mesh objects, components, build items with their transforms) in
// double precision. Section numbers refer to the 3MF Core Specification 1.3 (3MF Consortium); the
// package is an OPC zip archive whose root relationships name the 3D model part (§2.1).
#include "internal/io_detail.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <pugixml.hpp>
#include <zip.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>

namespace grainshape::io_detail {

namespace {

constexpr const char* material_namespace = "http://schemas.microsoft.com/3dmanufacturing/material/2015/02";
constexpr const char* production_namespace = "http://schemas.microsoft.com/3dmanufacturing/production/2015/06";
// Deflate cannot expand data by more than about 1032:1; a larger ratio is a corrupt or hostile entry.
constexpr std::uint64_t max_deflate_ratio = 1100;
// Components nest a level or two in real files; deeper nesting is refused (and catches cycles).
constexpr int max_component_depth = 64;
// Components and repeated build items may add at most this many vertices and triangles beyond those
// the file stores: a few KiB of nested components could otherwise ask for billions.
// (The fuzz build, fuzz/CMakeLists.txt, lowers it so that inputs near the limit stay fast under ASan.)
#ifndef GRAINSHAPE_MAX_INSTANCED_ELEMENTS
#define GRAINSHAPE_MAX_INSTANCED_ELEMENTS (std::uint64_t{1} << 25)
#endif
constexpr std::uint64_t max_instanced_elements = GRAINSHAPE_MAX_INSTANCED_ELEMENTS;

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};

std::string zip_entry(const std::string& path, zip_t* z, zip_int64_t index, const std::string& name, std::uint64_t archive_size) {
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(z, static_cast<zip_uint64_t>(index), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE))
    fail(path, "corrupt zip archive: cannot read the size of " + name);
  const std::uint64_t packed = (st.valid & ZIP_STAT_COMP_SIZE) ? st.comp_size : st.size;
  // The directory's sizes are only claims: a 138-byte archive claiming a 1 GiB entry made us allocate
  // 1 GiB before the read failed. The packed size must fit in the archive, and
  // the data is read in pieces, so memory follows the bytes that actually decompress.
  if (packed > archive_size)
    fail(path, "corrupt zip archive: " + name + " claims " + std::to_string(packed) + " compressed bytes, the archive holds " +
                   std::to_string(archive_size));
  if (st.size > packed * max_deflate_ratio + 65536)
    fail(path, "corrupt zip archive: " + name + " claims " + std::to_string(st.size) + " bytes from " +
                   std::to_string(packed) + " compressed");
  std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> f(zip_fopen_index(z, static_cast<zip_uint64_t>(index), 0), &zip_fclose);
  if (!f) fail(path, "cannot open " + name + " in the zip archive: " + zip_strerror(z));
  std::string data;
  char buffer[1 << 16];
  while (data.size() < st.size) {
    const zip_int64_t got = zip_fread(f.get(), buffer, std::min<zip_uint64_t>(sizeof buffer, st.size - data.size()));
    if (got <= 0) break;
    data.append(buffer, static_cast<std::size_t>(got));
  }
  if (data.size() != st.size) fail(path, name + " is truncated or corrupt in the zip archive");
  return data;
}

struct Component {
  std::uint64_t object = 0;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
};

struct Object {
  std::string name;
  std::string type = "model";
  bool has_mesh = false;
  std::vector<double> V;
  std::vector<std::array<std::int64_t, 3>> F;
  std::vector<Component> components;
  // Triangle and vertex counts with components expanded, for the size check before flattening.
  std::uint64_t expanded = 0;
  std::uint64_t expanded_vertices = 0;
  int state = 0; // 0 not counted, 1 counting, 2 counted
};

class ThreeMf {
public:
  ThreeMf(const std::string& path, const ReadOptions& options) : path_(path), options_(options) {}

  ParticleSet read(std::string_view data) {
    const std::string xml = model_part(data);
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_buffer(xml.data(), xml.size());
    if (!r) fail(path_, "3MF model part " + part_ + ": XML error at byte " + std::to_string(r.offset) + ": " + r.description());
    const pugi::xml_node model = doc.child("model");
    if (!model) fail(path_, "3MF model part " + part_ + " has no <model> root element (§3.4)");
    check_extensions(model);
    const pugi::xml_node resources = model.child("resources");
    for (pugi::xml_node o = resources.child("object"); o; o = o.next_sibling("object")) read_object(o);
    return build(model.child("build"));
  }

private:
  // ------------------------------------------------------------------------------------ package

  /// §2.1: the root relationships part names the 3D payload; 3D/3dmodel.model is the usual name.
  std::string model_part(std::string_view data) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(data.data(), data.size(), 0, &error);
    if (source == nullptr) fail(path_, std::string("cannot read the zip archive: ") + zip_error_strerror(&error));
    std::unique_ptr<zip_t, ZipCloser> z(zip_open_from_source(source, ZIP_RDONLY, &error));
    if (!z) {
      zip_source_free(source);
      const std::string why = zip_error_strerror(&error);
      zip_error_fini(&error);
      fail(path_, "not a 3MF file: not a zip archive (" + why + ")");
    }
    zip_error_fini(&error);
    std::string target;
    const zip_int64_t rels = zip_name_locate(z.get(), "_rels/.rels", ZIP_FL_NOCASE);
    if (rels >= 0) {
      const std::string text = zip_entry(path_, z.get(), rels, "_rels/.rels", data.size());
      pugi::xml_document doc;
      if (doc.load_buffer(text.data(), text.size()))
        for (pugi::xml_node r = doc.child("Relationships").child("Relationship"); r; r = r.next_sibling("Relationship")) {
          const std::string type = r.attribute("Type").as_string();
          if (type.size() >= 8 && type.compare(type.size() - 8, 8, "/3dmodel") == 0) {
            target = r.attribute("Target").as_string();
            break;
          }
        }
    }
    if (!target.empty() && target.front() == '/') target.erase(0, 1);
    if (target.empty()) target = "3D/3dmodel.model";
    const zip_int64_t index = zip_name_locate(z.get(), target.c_str(), ZIP_FL_NOCASE);
    if (index < 0)
      fail(path_, "not a 3MF file: the zip archive has no 3D model part (" + target +
                      (rels >= 0 ? ", named by _rels/.rels)" : "; no _rels/.rels)"));
    part_ = target;
    return zip_entry(path_, z.get(), index, target, data.size());
  }

  /// §2.3.1: extensions a consumer must understand are listed by prefix in `requiredextensions`. We
  /// understand the material extension (whose properties we ignore); others go to assimp.
  void check_extensions(pugi::xml_node model) {
    const std::vector<std::string_view> required = split(model.attribute("requiredextensions").as_string());
    for (const auto prefix : required) {
      const std::string ns = model.attribute(("xmlns:" + std::string(prefix)).c_str()).as_string();
      if (ns != material_namespace) throw NotCoreGeometry("3MF requires extension " + (ns.empty() ? std::string(prefix) : ns));
    }
    for (const pugi::xml_attribute a : model.attributes()) {
      const std::string name = a.name();
      if (name.rfind("xmlns:", 0) == 0 && std::string(a.value()) == production_namespace) production_prefix_ = name.substr(6);
    }
  }

  // ------------------------------------------------------------------------------------ numbers

  double number(pugi::xml_node n, const char* attr, const std::string& where) const {
    const pugi::xml_attribute a = n.attribute(attr);
    double v = 0;
    if (!a) fail(path_, "3MF " + where + " has no '" + attr + "' attribute");
    if (!parse_double(trim(a.value()), v) || !std::isfinite(v))
      fail(path_, "3MF " + where + ": '" + attr + "' is not a finite number: " + quote(a.value()));
    return v;
  }

  std::int64_t index(pugi::xml_node n, const char* attr, const std::string& where) const {
    const pugi::xml_attribute a = n.attribute(attr);
    std::int64_t v = 0;
    if (!a) fail(path_, "3MF " + where + " has no '" + attr + "' attribute");
    if (!parse_int(trim(a.value()), v) || v < 0)
      fail(path_, "3MF " + where + ": '" + attr + "' is not a non-negative integer: " + quote(a.value()));
    return v;
  }

  /// §3.3: "m00 m01 m02 m10 m11 m12 m20 m21 m22 m30 m31 m32" maps a point (x, y, z) to
  /// (x m00 + y m10 + z m20 + m30, ...), i.e. row vectors times the matrix.
  Eigen::Matrix4d transform(pugi::xml_node n, const std::string& where) const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const pugi::xml_attribute a = n.attribute("transform");
    if (!a) return m;
    const auto t = split(a.value());
    if (t.size() != 12) fail(path_, "3MF " + where + ": transform has " + std::to_string(t.size()) + " numbers, needs 12 (§3.3)");
    double v[12];
    for (std::size_t i = 0; i < 12; ++i)
      if (!parse_double(t[i], v[i]) || !std::isfinite(v[i]))
        fail(path_, "3MF " + where + ": transform holds " + quote(t[i]) + ", not a finite number");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = v[3 * c + r];
      m(r, 3) = v[9 + r];
    }
    return m;
  }

  // ------------------------------------------------------------------------------------ objects

  /// §4.1 meshes (vertices, triangles) and §4.2 components.
  void read_object(pugi::xml_node o) {
    const std::string where0 = "object";
    const auto id = static_cast<std::uint64_t>(index(o, "id", where0));
    const std::string where = "object " + std::to_string(id);
    Object obj;
    obj.name = o.attribute("name").as_string();
    if (const pugi::xml_attribute t = o.attribute("type")) obj.type = t.as_string();
    if (o.attribute("pid") || o.attribute("pindex")) ++material_properties_;
    if (const pugi::xml_node mesh = o.child("mesh")) {
      obj.has_mesh = true;
      const pugi::xml_node vertices = mesh.child("vertices");
      const pugi::xml_node triangles = mesh.child("triangles");
      if (!vertices && triangles.child("triangle")) fail(path_, "3MF " + where + ": mesh has triangles but no <vertices> (§4.1)");
      std::size_t n = 0;
      for (pugi::xml_node v = vertices.child("vertex"); v; v = v.next_sibling("vertex"), ++n) {
        const std::string vw = where + " vertex " + std::to_string(n);
        obj.V.push_back(number(v, "x", vw));
        obj.V.push_back(number(v, "y", vw));
        obj.V.push_back(number(v, "z", vw));
      }
      const auto nv = static_cast<std::int64_t>(n);
      std::size_t k = 0;
      for (pugi::xml_node t = triangles.child("triangle"); t; t = t.next_sibling("triangle"), ++k) {
        const std::string tw = where + " triangle " + std::to_string(k);
        std::array<std::int64_t, 3> f{index(t, "v1", tw), index(t, "v2", tw), index(t, "v3", tw)};
        for (auto v : f)
          if (v >= nv)
            fail(path_, "3MF " + tw + " refers to vertex " + std::to_string(v) + ", out of range (the object has " +
                            std::to_string(nv) + " vertices)");
        if (t.attribute("pid") || t.attribute("p1")) ++material_properties_;
        obj.F.push_back(f);
      }
    }
    if (const pugi::xml_node comps = o.child("components")) {
      std::size_t k = 0;
      for (pugi::xml_node c = comps.child("component"); c; c = c.next_sibling("component"), ++k) {
        const std::string cw = where + " component " + std::to_string(k);
        if (!production_prefix_.empty() && c.attribute((production_prefix_ + ":path").c_str()))
          throw NotCoreGeometry("3MF " + cw + " refers to another model part (production extension)");
        obj.components.push_back(Component{static_cast<std::uint64_t>(index(c, "objectid", cw)), transform(c, cw)});
      }
    }
    if (!objects_.emplace(id, std::move(obj)).second) fail(path_, "3MF: two objects have id " + std::to_string(id) + " (§4)");
  }

  Object& object(std::uint64_t id, const std::string& referrer) {
    const auto it = objects_.find(id);
    if (it == objects_.end()) fail(path_, "3MF " + referrer + " refers to object " + std::to_string(id) + ", which is not defined");
    return it->second;
  }

  /// Triangles of an object with its components expanded (saturating), refusing cycles (§4.2 forbids
  /// an object to reference itself, directly or not) and deep nesting.
  std::uint64_t expanded_triangles(std::uint64_t id, const std::string& referrer, int depth) {
    Object& o = object(id, referrer);
    if (o.state == 2) return o.expanded;
    if (o.state == 1) fail(path_, "3MF object " + std::to_string(id) + " contains itself through its components (§4.2)");
    if (depth > max_component_depth)
      fail(path_, "3MF components nest deeper than " + std::to_string(max_component_depth) + " levels");
    o.state = 1;
    std::uint64_t total = o.F.size();
    std::uint64_t vertices = o.V.size() / 3;
    const std::uint64_t cap = std::numeric_limits<std::uint64_t>::max() / 2;
    for (std::size_t k = 0; k < o.components.size(); ++k) {
      const std::uint64_t c = expanded_triangles(o.components[k].object, "object " + std::to_string(id) + " component " + std::to_string(k), depth + 1);
      total = std::min(cap, total + c);
      vertices = std::min(cap, vertices + object(o.components[k].object, "").expanded_vertices);
    }
    o.state = 2; // map references stay valid while the map grows
    o.expanded = total;
    o.expanded_vertices = vertices;
    return total;
  }

  void flatten(const Object& o, const Eigen::Matrix4d& T, RawMesh& raw, int depth) {
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    // A mirroring transform turns an outward mesh inside out; swapping two corners keeps it outward.
    const bool mirrored = A.determinant() < 0;
    const auto base = static_cast<std::int64_t>(raw.V.size() / 3);
    for (std::size_t v = 0; v < o.V.size() / 3; ++v) {
      const Eigen::Vector3d q = A * Eigen::Vector3d(o.V[3 * v], o.V[3 * v + 1], o.V[3 * v + 2]) + t;
      raw.V.insert(raw.V.end(), q.data(), q.data() + 3);
    }
    for (const auto& f : o.F)
      raw.F.push_back(mirrored ? std::array<std::int64_t, 3>{base + f[0], base + f[2], base + f[1]}
                               : std::array<std::int64_t, 3>{base + f[0], base + f[1], base + f[2]});
    for (const Component& c : o.components) flatten(objects_.at(c.object), T * c.transform, raw, depth + 1);
  }

  /// §3.4.2 / §3.4.3: every build item is one particle.
  ParticleSet build(pugi::xml_node build) {
    ParticleSet out;
    std::size_t skipped = 0, k = 0;
    std::uint64_t stored = 0, instanced = 0; // vertices and triangles in the file / of the build items
    for (const auto& [id, o] : objects_) stored += o.V.size() / 3 + o.F.size();
    for (pugi::xml_node item = build.child("item"); item; item = item.next_sibling("item"), ++k) {
      const std::string where = "build item " + std::to_string(k);
      const auto id = static_cast<std::uint64_t>(index(item, "objectid", where));
      if (!production_prefix_.empty() && item.attribute((production_prefix_ + ":path").c_str()))
        throw NotCoreGeometry("3MF " + where + " refers to another model part (production extension)");
      const Object& o = object(id, where);
      if (o.type == "support" || o.type == "other") {
        ++skipped;
        continue;
      }
      const std::uint64_t triangles = expanded_triangles(id, where, 0);
      if (triangles > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        fail(path_, "3MF " + where + " expands to " + std::to_string(triangles) + " triangles, too many for 32-bit indices");
      instanced += triangles + objects_.at(id).expanded_vertices;
      if (instanced > stored + max_instanced_elements)
        fail(path_, "3MF " + where + ": the build items expand (through components and repeated items) to " +
                        std::to_string(instanced) + " vertices and triangles, more than the " + std::to_string(stored) +
                        " the file stores plus " + std::to_string(max_instanced_elements) + " (corrupt or hostile file?)");
      RawMesh raw;
      flatten(o, transform(item, where), raw, 0);
      Particle p;
      p.name = o.name;
      for (std::size_t c = 0; p.name.empty() && c < o.components.size(); ++c) p.name = objects_.at(o.components[c].object).name;
      if (raw.F.empty()) fail(path_, "3MF " + where + ": object " + std::to_string(id) + " has no triangles");
      p.mesh = finalize(path_, std::move(raw), options_);
      out.push_back(std::move(p));
    }
    if (skipped > 0)
      warn(options_, path_, "3MF: " + std::to_string(skipped) + " build item" + (skipped == 1 ? "" : "s") +
                                " of type support or other ignored (not parts)");
    if (material_properties_ > 0)
      warn(options_, path_, "3MF: material and colour properties (on " + std::to_string(material_properties_) +
                                " objects and triangles) ignored; the geometry is read");
    if (out.empty()) fail(path_, k == 0 ? "no triangles in file (3MF build has no items, §3.4.2)" : "no triangles in file (no 3MF build item is a part)");
    return out;
  }

  const std::string& path_;
  const ReadOptions& options_;
  std::string part_;
  std::string production_prefix_;
  std::map<std::uint64_t, Object> objects_;
  std::size_t material_properties_ = 0;
};

} // namespace

ParticleSet read_3mf(const std::string& path, std::string_view data, const ReadOptions& options) {
  ThreeMf reader(path, options);
  return reader.read(data);
}

} // namespace grainshape::io_detail
