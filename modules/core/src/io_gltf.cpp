// glTF 2.0 reader (.gltf JSON with data-URI or external buffers, .glb binary container): the core
// geometry of the default scene in double precision. Section numbers refer to the glTF 2.0
// specification (Khronos, version 2.0.1).
#include "internal/io_detail.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <deque>
#include <optional>
#include <set>

namespace grainshape::io_detail {

namespace {

using Json = nlohmann::json;

constexpr std::uint32_t glb_magic = 0x46546C67;      // "glTF", §4.4.2
constexpr std::uint32_t chunk_json = 0x4E4F534A;     // "JSON", §4.4.3.1
constexpr std::uint32_t chunk_bin = 0x004E4942;      // "BIN\0"
// Nodes may instance a mesh many times; the instances may add at most this many vertices and triangles
// beyond what the buffers can hold (a 1 MB GLB could otherwise ask for billions).
// (The fuzz build, fuzz/CMakeLists.txt, lowers it so that inputs near the limit stay fast under ASan.)
#ifndef GRAINSHAPE_MAX_INSTANCED_ELEMENTS
#define GRAINSHAPE_MAX_INSTANCED_ELEMENTS (std::uint64_t{1} << 25)
#endif
constexpr std::uint64_t max_instanced_elements = GRAINSHAPE_MAX_INSTANCED_ELEMENTS;

std::uint32_t u32_at(std::string_view d, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(d[at + static_cast<std::size_t>(k)]);
  return v;
}

/// Extensions that change nothing about positions and indices (materials, textures, lights, ...) may
/// be required without stopping us; any other required extension (Draco, meshopt, ...) goes to assimp.
bool harmless_extension(const std::string& name) {
  return name.rfind("KHR_materials_", 0) == 0 || name.rfind("KHR_texture_", 0) == 0 || name == "KHR_lights_punctual" ||
         name == "KHR_mesh_quantization";
}

class Gltf {
public:
  Gltf(const std::string& path, const ReadOptions& options) : path_(path), options_(options) {}

  ParticleSet read(std::string_view data) {
    std::string_view json_text = data;
    if (looks_like_glb(data)) json_text = split_glb(data);
    try {
      doc_ = Json::parse(json_text.begin(), json_text.end());
    } catch (const Json::exception& e) {
      fail(path_, std::string(glb_ ? "GLB JSON chunk" : "glTF") + " is not valid JSON: " + e.what());
    }
    if (!doc_.is_object()) fail(path_, "glTF: the JSON document is not an object");
    check_asset();
    load_buffers();
    return walk_scene();
  }

private:
  // ------------------------------------------------------------------------------------ container

  /// §4.4: 12-byte header, then chunks of (length, type, data). The JSON chunk comes first.
  std::string_view split_glb(std::string_view data) {
    glb_ = true;
    if (data.size() < 12) fail(path_, "truncated GLB: " + std::to_string(data.size()) + " bytes, the header alone needs 12");
    const std::uint32_t version = u32_at(data, 4);
    if (version != 2) throw NotCoreGeometry("GLB version " + std::to_string(version) + " (we read glTF 2.0)");
    const std::uint64_t length = u32_at(data, 8);
    if (length > data.size())
      fail(path_, "truncated GLB: header says " + std::to_string(length) + " bytes, file holds " + std::to_string(data.size()));
    if (length < data.size())
      warn(options_, path_, "GLB: " + std::to_string(data.size() - length) + " bytes after the length the header gives; ignored");
    data = data.substr(0, length);
    std::string_view json;
    std::size_t at = 12;
    for (int chunk = 0; at < data.size(); ++chunk) {
      if (data.size() - at < 8)
        fail(path_, "truncated GLB: chunk " + std::to_string(chunk) + " header at byte " + std::to_string(at) + " is cut off");
      const std::uint64_t n = u32_at(data, at);
      const std::uint32_t type = u32_at(data, at + 4);
      if (n > data.size() - at - 8)
        fail(path_, "GLB chunk " + std::to_string(chunk) + " length " + std::to_string(n) + " runs past the end of the file (" +
                        std::to_string(data.size() - at - 8) + " bytes left)");
      const std::string_view body = data.substr(at + 8, static_cast<std::size_t>(n));
      if (chunk == 0 && type != chunk_json) fail(path_, "GLB: the first chunk is not JSON (§4.4.3.1)");
      if (chunk == 0) json = body;
      if (type == chunk_bin && !bin_) bin_ = body;
      at += 8 + static_cast<std::size_t>(n);
      // §4.4.3.1 pads every chunk to 4 bytes. Some writers declared the unpadded length and then padded
      // (or did not pad at all): take the next chunk where its header makes sense.
      if (n % 4 != 0) {
        const std::size_t padded = at + (4 - n % 4);
        const bool here_ok = data.size() - at >= 8 && u32_at(data, at + 4) == chunk_bin;
        if (!here_ok && padded <= data.size()) at = padded;
        if (chunk == 0)
          warn(options_, path_, "GLB: the JSON chunk's length " + std::to_string(n) +
                                    " is not a multiple of 4 (§4.4.3.1 requires padding); read as is");
      }
    }
    // Padding is spaces by §4.4.3.2; some writers padded with NUL bytes, which no JSON parser accepts.
    while (!json.empty() && (json.back() == '\0' || json.back() == ' ')) json.remove_suffix(1);
    if (json.empty()) fail(path_, "GLB without a JSON chunk");
    return json;
  }

  // --------------------------------------------------------------------------------- JSON access

  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    fail(path_, "glTF " + where + ": " + what);
  }

  const Json& array(const char* key) const {
    static const Json empty = Json::array();
    const auto it = doc_.find(key);
    if (it == doc_.end()) return empty;
    if (!it->is_array()) bad(key, "is not an array");
    return *it;
  }

  const Json& element(const char* key, std::uint64_t index, const std::string& referrer) const {
    const Json& a = array(key);
    if (index >= a.size())
      bad(referrer, std::string("refers to ") + key + "[" + std::to_string(index) + "], which does not exist (" +
                        std::to_string(a.size()) + " defined)");
    if (!a[index].is_object()) bad(std::string(key) + "[" + std::to_string(index) + "]", "is not an object");
    return a[index];
  }

  /// A non-negative integer property, or `fallback` when absent (-1: required).
  std::uint64_t uint(const Json& obj, const char* key, std::int64_t fallback, const std::string& where) const {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (fallback < 0) bad(where, std::string("has no '") + key + "'");
      return static_cast<std::uint64_t>(fallback);
    }
    if (it->is_number_unsigned()) return it->get<std::uint64_t>();
    if (it->is_number_float()) {
      const double d = it->get<double>();
      if (d >= 0 && d < 9e15 && d == std::floor(d)) return static_cast<std::uint64_t>(d);
    }
    bad(where, std::string("'") + key + "' is not a non-negative integer");
  }

  std::vector<double> numbers(const Json& obj, const char* key, std::size_t n, const std::string& where) const {
    const Json& a = obj.at(key);
    if (!a.is_array() || a.size() != n) bad(where, std::string("'") + key + "' is not an array of " + std::to_string(n) + " numbers");
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!a[i].is_number()) bad(where, std::string("'") + key + "' holds a non-number");
      out[i] = a[i].get<double>();
      if (!std::isfinite(out[i])) bad(where, std::string("'") + key + "' holds a non-finite number");
    }
    return out;
  }

  static std::string name_of(const Json& obj) {
    const auto it = obj.find("name");
    return it != obj.end() && it->is_string() ? it->get<std::string>() : std::string();
  }

  // ------------------------------------------------------------------------------------ document

  void check_asset() {
    const auto asset = doc_.find("asset");
    if (asset == doc_.end() || !asset->is_object()) fail(path_, "glTF: no 'asset' object (§3.2 requires one)");
    const auto version = asset->find("version");
    if (version == asset->end() || !version->is_string()) fail(path_, "glTF: 'asset' has no 'version'");
    const std::string v = version->get<std::string>();
    if (v.rfind("2.", 0) != 0) throw NotCoreGeometry("glTF version " + v + " (we read 2.x)");
    if (const auto req = doc_.find("extensionsRequired"); req != doc_.end() && req->is_array())
      for (const Json& e : *req)
        if (e.is_string() && !harmless_extension(e.get<std::string>()))
          throw NotCoreGeometry("glTF requires extension " + e.get<std::string>());
  }

  static int base64_value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  }

  std::string decode_base64(std::string_view text, const std::string& where) const {
    std::string out;
    out.reserve(text.size() / 4 * 3 + 3);
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : text) {
      if (c == '=') break;
      if (c == '\n' || c == '\r' || c == ' ') continue;
      const int v = base64_value(c);
      if (v < 0) bad(where, "data URI holds a character that is not base64");
      acc = (acc << 6) | static_cast<std::uint32_t>(v);
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        out.push_back(static_cast<char>((acc >> bits) & 0xFF));
      }
    }
    return out;
  }

  static std::string percent_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
          std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
        out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
        i += 2;
      } else {
        out.push_back(s[i]);
      }
    }
    return out;
  }

  /// §3.6.1.1: a buffer is the GLB BIN chunk (no uri), a data URI, or a file relative to the .gltf.
  void load_buffers() {
    const Json& buffers = array("buffers");
    for (std::size_t b = 0; b < buffers.size(); ++b) {
      const std::string where = "buffers[" + std::to_string(b) + "]";
      if (!buffers[b].is_object()) bad(where, "is not an object");
      const std::uint64_t length = uint(buffers[b], "byteLength", -1, where);
      const auto uri = buffers[b].find("uri");
      if (uri == buffers[b].end()) {
        if (b != 0 || !glb_) bad(where, "has no 'uri' (only the first buffer of a GLB file may use the BIN chunk)");
        if (!bin_) bad(where, "refers to the GLB BIN chunk, but the file has none");
        if (bin_->size() < length)
          bad(where, "byteLength " + std::to_string(length) + " exceeds the GLB BIN chunk (" + std::to_string(bin_->size()) + " bytes)");
        buffers_.emplace_back(*bin_);
        continue;
      }
      if (!uri->is_string()) bad(where, "'uri' is not a string");
      const std::string u = uri->get<std::string>();
      std::string_view view;
      if (u.rfind("data:", 0) == 0) {
        const auto comma = u.find(',');
        if (comma == std::string::npos || u.substr(0, comma).find(";base64") == std::string::npos)
          bad(where, "data URI is not base64-encoded");
        // Base64 holds 3 bytes per 4 characters: check before decoding.
        if ((u.size() - comma - 1) / 4 * 3 + 3 < length)
          bad(where, "byteLength " + std::to_string(length) + " exceeds what its data URI holds");
        owned_.push_back(decode_base64(std::string_view(u).substr(comma + 1), where));
      } else {
        if (u.find("://") != std::string::npos) bad(where, "refers to " + quote(u) + ": only local files are read");
        namespace fs = std::filesystem;
        const fs::path file = fs::path(path_).parent_path() / percent_decode(u);
        std::error_code ec;
        const auto size = fs::file_size(file, ec);
        if (!ec && size < length)
          bad(where, "byteLength " + std::to_string(length) + " exceeds the file " + file.string() + " (" +
                         std::to_string(size) + " bytes)");
        try {
          owned_.push_back(read_file(file.string()));
        } catch (const IOError& e) {
          bad(where, e.what());
        }
      }
      if (owned_.back().size() < length)
        bad(where, "byteLength " + std::to_string(length) + " exceeds its data (" + std::to_string(owned_.back().size()) + " bytes)");
      view = owned_.back();
      buffers_.push_back(view.substr(0, static_cast<std::size_t>(length)));
    }
    // Every vertex takes at least 3 bytes (VEC3 of bytes) and every triangle at least one index byte.
    for (const auto b : buffers_) stored_ += b.size();
  }

  // ----------------------------------------------------------------------------------- accessors

  struct Accessor {
    std::string_view bytes; ///< from the first element's first byte
    std::uint64_t count = 0;
    std::uint64_t stride = 0;
    std::uint32_t component = 0;
    int components = 0;
    bool normalized = false;
  };

  static std::size_t component_size(std::uint32_t c) {
    switch (c) {
    case 5120: // BYTE
    case 5121: return 1; // UNSIGNED_BYTE
    case 5122: // SHORT
    case 5123: return 2; // UNSIGNED_SHORT
    case 5125: // UNSIGNED_INT
    case 5126: return 4; // FLOAT
    default: return 0;
    }
  }

  /// §3.6.2: checks type, component type and every offset against the buffer view and buffer before
  /// anything is read.
  Accessor accessor(std::uint64_t index, const char* expected_type, const std::string& referrer) {
    const std::string where = "accessors[" + std::to_string(index) + "]";
    const Json& a = element("accessors", index, referrer);
    if (a.contains("sparse")) throw NotCoreGeometry(where + " is sparse");
    Accessor out;
    out.count = uint(a, "count", -1, where);
    out.component = static_cast<std::uint32_t>(uint(a, "componentType", -1, where));
    const std::size_t csize = component_size(out.component);
    if (csize == 0) bad(where, "unknown componentType " + std::to_string(out.component) + " (§3.6.2.2)");
    const auto type = a.find("type");
    if (type == a.end() || !type->is_string() || type->get<std::string>() != expected_type)
      bad(where, std::string("type is not ") + expected_type + " (" + referrer + " needs " + expected_type + ")");
    out.components = std::string(expected_type) == "VEC3" ? 3 : 1;
    if (const auto n = a.find("normalized"); n != a.end() && n->is_boolean()) out.normalized = n->get<bool>();
    if (!a.contains("bufferView")) throw NotCoreGeometry(where + " has no bufferView (all zeros or sparse)");
    const std::uint64_t view_index = uint(a, "bufferView", -1, where);
    const std::string vwhere = "bufferViews[" + std::to_string(view_index) + "]";
    const Json& v = element("bufferViews", view_index, where);
    const std::uint64_t buffer = uint(v, "buffer", -1, vwhere);
    if (buffer >= buffers_.size())
      bad(vwhere, "refers to buffers[" + std::to_string(buffer) + "], which does not exist (" + std::to_string(buffers_.size()) + " defined)");
    const std::uint64_t view_offset = uint(v, "byteOffset", 0, vwhere);
    const std::uint64_t view_length = uint(v, "byteLength", -1, vwhere);
    const std::string_view data = buffers_[buffer];
    if (view_offset > data.size() || view_length > data.size() - view_offset)
      bad(vwhere, "bytes " + std::to_string(view_offset) + " + " + std::to_string(view_length) + " run past the end of buffers[" +
                      std::to_string(buffer) + "] (" + std::to_string(data.size()) + " bytes)");
    const std::uint64_t element_size = csize * static_cast<std::uint64_t>(out.components);
    out.stride = uint(v, "byteStride", 0, vwhere);
    if (out.stride == 0) out.stride = element_size;
    else if (out.stride < element_size || out.stride > 252 || out.stride % 4 != 0)
      bad(vwhere, "byteStride " + std::to_string(out.stride) + " is not a multiple of 4 between " + std::to_string(element_size) +
                      " and 252 (§3.6.2.4)");
    const std::uint64_t offset = uint(a, "byteOffset", 0, where);
    if (out.count == 0) bad(where, "count is 0");
    // The last element ends at offset + stride * (count - 1) + element size; count is bounded first so
    // that the product cannot overflow.
    if (offset > view_length || out.count > view_length ||
        (out.count - 1) * out.stride + element_size > view_length - offset)
      bad(where, std::to_string(out.count) + " elements of " + std::to_string(element_size) + " bytes (stride " +
                     std::to_string(out.stride) + ") from byte " + std::to_string(offset) + " run past the end of " + vwhere +
                     " (" + std::to_string(view_length) + " bytes)");
    out.bytes = data.substr(static_cast<std::size_t>(view_offset + offset));
    return out;
  }

  static double component_value(const Accessor& a, const char* p) {
    switch (a.component) {
    case 5126: {
      float f;
      std::memcpy(&f, p, 4);
      return static_cast<double>(f);
    }
    case 5120: {
      const auto c = static_cast<std::int8_t>(*p);
      return a.normalized ? std::max(c / 127.0, -1.0) : c; // §3.11 (KHR_mesh_quantization) normalisation
    }
    case 5121: {
      const auto c = static_cast<unsigned char>(*p);
      return a.normalized ? c / 255.0 : c;
    }
    case 5122: {
      std::int16_t c;
      std::memcpy(&c, p, 2);
      return a.normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case 5123: {
      std::uint16_t c;
      std::memcpy(&c, p, 2);
      return a.normalized ? c / 65535.0 : c;
    }
    default: {
      std::uint32_t c;
      std::memcpy(&c, p, 4);
      return c;
    }
    }
  }

  std::vector<double> vec3s(std::uint64_t index, const std::string& referrer) {
    const Accessor a = accessor(index, "VEC3", referrer);
    if (a.component == 5125)
      bad("accessors[" + std::to_string(index) + "]", "VEC3 of UNSIGNED_INT is not a valid attribute type (§3.7.2.1)");
    std::vector<double> out(3 * a.count);
    const std::size_t cs = component_size(a.component);
    for (std::uint64_t i = 0; i < a.count; ++i)
      for (std::size_t k = 0; k < 3; ++k)
        out[3 * i + k] = component_value(a, a.bytes.data() + i * a.stride + k * cs);
    return out;
  }

  std::vector<std::uint32_t> indices(std::uint64_t index, const std::string& referrer) {
    const Accessor a = accessor(index, "SCALAR", referrer);
    if (a.component != 5121 && a.component != 5123 && a.component != 5125)
      bad("accessors[" + std::to_string(index) + "]", "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (§3.7.2.1)");
    std::vector<std::uint32_t> out(a.count);
    for (std::uint64_t i = 0; i < a.count; ++i)
      out[i] = static_cast<std::uint32_t>(component_value(a, a.bytes.data() + i * a.stride));
    return out;
  }

  // ---------------------------------------------------------------------------------- hierarchy

  /// §3.5.3: `matrix` (column-major) or translation * rotation * scale.
  Eigen::Matrix4d local_transform(const Json& node, const std::string& where) const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.contains("matrix")) {
      const auto v = numbers(node, "matrix", 16, where);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m(r, c) = v[static_cast<std::size_t>(4 * c + r)];
      return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.contains("translation")) {
      const auto v = numbers(node, "translation", 3, where);
      t.translate(Eigen::Vector3d(v[0], v[1], v[2]));
    }
    if (node.contains("rotation")) {
      const auto q = numbers(node, "rotation", 4, where); // x y z w
      Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
      if (quat.norm() == 0) bad(where, "'rotation' is the zero quaternion");
      t.rotate(quat.normalized().toRotationMatrix());
    }
    if (node.contains("scale")) {
      const auto v = numbers(node, "scale", 3, where);
      t.scale(Eigen::Vector3d(v[0], v[1], v[2]));
    }
    return t.matrix();
  }

  /// The vertices and indices the triangle primitives of meshes[m] declare (accessor counts only;
  /// anything malformed counts 0 here and is reported when the mesh is read).
  std::uint64_t declared_elements(std::uint64_t m) const {
    const auto count = [&](const Json& index) -> std::uint64_t {
      const auto accessors = doc_.find("accessors");
      if (!index.is_number_unsigned() || accessors == doc_.end() || !accessors->is_array()) return 0;
      const std::uint64_t i = index.get<std::uint64_t>();
      if (i >= accessors->size() || !(*accessors)[i].is_object()) return 0;
      const auto c = (*accessors)[i].find("count");
      return c != (*accessors)[i].end() && c->is_number_unsigned() ? std::min<std::uint64_t>(c->get<std::uint64_t>(), 1ULL << 40) : 0;
    };
    const auto meshes = doc_.find("meshes");
    if (meshes == doc_.end() || !meshes->is_array() || m >= meshes->size() || !(*meshes)[m].is_object()) return 0;
    const auto prims = (*meshes)[m].find("primitives");
    if (prims == (*meshes)[m].end() || !prims->is_array()) return 0;
    std::uint64_t total = 0;
    for (const Json& prim : *prims) {
      if (!prim.is_object()) continue;
      if (const auto mode = prim.find("mode"); mode != prim.end() && mode->is_number_unsigned() && mode->get<std::uint64_t>() < 4)
        continue;
      const auto attrs = prim.find("attributes");
      if (attrs == prim.end() || !attrs->is_object() || !attrs->contains("POSITION")) continue;
      const std::uint64_t nv = count((*attrs)["POSITION"]);
      const auto idx = prim.find("indices");
      total += nv + (idx != prim.end() ? count(*idx) : nv);
    }
    return total;
  }

  /// Nodes may instance a mesh many times: the instances are counted from the accessors' declared
  /// counts and refused before anything is read when they far exceed what the buffers can hold (every
  /// vertex takes at least 3 bytes, every index 1).
  void check_instances(const Json& nodes) const {
    std::map<std::uint64_t, std::uint64_t> per_mesh;
    std::uint64_t planned = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Json& n = nodes[k];
      if (!n.is_object()) continue;
      const auto m = n.find("mesh");
      if (m == n.end() || !m->is_number_unsigned()) continue;
      const std::uint64_t index = m->get<std::uint64_t>();
      auto it = per_mesh.find(index);
      if (it == per_mesh.end()) it = per_mesh.emplace(index, declared_elements(index)).first;
      planned += it->second;
      if (planned > stored_ + max_instanced_elements)
        fail(path_, "glTF: nodes[" + std::to_string(k) + "] brings the mesh instances to " + std::to_string(planned) +
                        " vertices and indices, more than the " + std::to_string(stored_) +
                        " buffer bytes hold plus " + std::to_string(max_instanced_elements) + " (corrupt or hostile file?)");
    }
  }

  ParticleSet walk_scene() {
    const Json& nodes = array("nodes");
    check_instances(nodes);
    std::vector<std::uint64_t> roots;
    const Json& scenes = array("scenes");
    if (!scenes.empty()) {
      const std::uint64_t s = doc_.contains("scene") ? uint(doc_, "scene", -1, "document") : 0;
      const Json& scene = element("scenes", s, "'scene'");
      if (const auto it = scene.find("nodes"); it != scene.end()) {
        if (!it->is_array()) bad("scenes[" + std::to_string(s) + "]", "'nodes' is not an array");
        for (const Json& n : *it) {
          if (!n.is_number_unsigned()) bad("scenes[" + std::to_string(s) + "]", "'nodes' holds a non-index");
          roots.push_back(n.get<std::uint64_t>());
        }
      }
      if (scenes.size() > 1)
        warn(options_, path_, "glTF: " + std::to_string(scenes.size() - 1) + " scenes besides scene " + std::to_string(s) + " ignored");
    } else {
      // No scene (§3.5.1 allows it): every node that is nobody's child is a root.
      std::set<std::uint64_t> children;
      for (const Json& n : nodes)
        if (n.is_object())
          if (const auto c = n.find("children"); c != n.end() && c->is_array())
            for (const Json& i : *c)
              if (i.is_number_unsigned()) children.insert(i.get<std::uint64_t>());
      for (std::uint64_t i = 0; i < nodes.size(); ++i)
        if (!children.count(i)) roots.push_back(i);
    }

    ParticleSet out;
    std::vector<bool> seen(nodes.size(), false);
    // Depth-first with an explicit stack: a hostile file's node chain cannot exhaust the call stack.
    std::vector<std::pair<std::uint64_t, Eigen::Matrix4d>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, Eigen::Matrix4d::Identity());
    std::size_t skinned = 0, morphed = 0, non_triangles = 0;
    while (!stack.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      const std::string where = "nodes[" + std::to_string(index) + "]";
      const Json& node = element("nodes", index, "the scene");
      if (seen[index]) bad(where, "appears twice in the node hierarchy (§3.5.3: nodes form disjoint strict trees)");
      seen[index] = true;
      const Eigen::Matrix4d T = parent * local_transform(node, where);
      if (node.contains("skin")) ++skinned;
      if (node.contains("mesh")) {
        const std::uint64_t m = uint(node, "mesh", -1, where);
        Particle p;
        p.name = name_of(node);
        RawMesh raw = mesh(m, T, where, morphed, non_triangles);
        if (p.name.empty()) p.name = raw.name;
        if (!raw.F.empty()) {
          p.mesh = finalize(path_, std::move(raw), options_);
          out.push_back(std::move(p));
        }
      }
      if (const auto c = node.find("children"); c != node.end()) {
        if (!c->is_array()) bad(where, "'children' is not an array");
        for (auto it = c->rbegin(); it != c->rend(); ++it) {
          if (!it->is_number_unsigned()) bad(where, "'children' holds a non-index");
          stack.emplace_back(it->get<std::uint64_t>(), T);
        }
      }
    }
    if (skinned > 0)
      warn(options_, path_, "glTF: skins of " + std::to_string(skinned) + " nodes ignored (the meshes are read in their bind pose)");
    if (morphed > 0)
      warn(options_, path_, "glTF: morph targets of " + std::to_string(morphed) + " primitives ignored (base geometry read)");
    if (non_triangles > 0)
      warn(options_, path_, "glTF: " + std::to_string(non_triangles) + " point or line primitives ignored (not a surface)");
    if (out.empty()) fail(path_, "no triangles in file (glTF scene without triangle meshes)");
    return out;
  }

  /// §3.7.2: every primitive of the mesh, transformed by T; triangles, strips and fans.
  RawMesh mesh(std::uint64_t index, const Eigen::Matrix4d& T, const std::string& referrer, std::size_t& morphed,
               std::size_t& non_triangles) {
    const std::string where = "meshes[" + std::to_string(index) + "]";
    const Json& m = element("meshes", index, referrer);
    RawMesh raw;
    raw.name = name_of(m);
    const auto prims = m.find("primitives");
    if (prims == m.end() || !prims->is_array()) bad(where, "has no 'primitives' array");
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    // §3.7.2.1: a negative determinant of the global transform reverses the winding order.
    const bool mirrored = A.determinant() < 0;
    const Eigen::Matrix3d normal_matrix = A.inverse().transpose();
    bool normals = options_.keep_normals && normal_matrix.allFinite();
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const std::string pwhere = where + ".primitives[" + std::to_string(p) + "]";
      const Json& prim = (*prims)[p];
      if (!prim.is_object()) bad(pwhere, "is not an object");
      const std::uint64_t mode = uint(prim, "mode", 4, pwhere);
      if (mode > 6) bad(pwhere, "unknown mode " + std::to_string(mode) + " (§3.7.2.1)");
      if (mode < 4) {
        ++non_triangles;
        continue;
      }
      if (prim.contains("extensions") && prim["extensions"].is_object() &&
          prim["extensions"].contains("KHR_draco_mesh_compression"))
        throw NotCoreGeometry(pwhere + " is Draco-compressed");
      if (prim.contains("targets")) ++morphed;
      const auto attrs = prim.find("attributes");
      if (attrs == prim.end() || !attrs->is_object() || !attrs->contains("POSITION"))
        bad(pwhere, "has no POSITION attribute");
      const std::vector<double> pos = vec3s(uint(*attrs, "POSITION", -1, pwhere), pwhere + " POSITION");
      const std::uint64_t nv = pos.size() / 3;
      std::vector<double> nrm;
      if (normals && attrs->contains("NORMAL")) {
        nrm = vec3s(uint(*attrs, "NORMAL", -1, pwhere), pwhere + " NORMAL");
        if (nrm.size() != pos.size()) bad(pwhere, "NORMAL and POSITION counts differ");
      } else {
        normals = false;
      }
      std::vector<std::uint32_t> idx;
      if (prim.contains("indices")) {
        idx = indices(uint(prim, "indices", -1, pwhere), pwhere + " indices");
        for (std::size_t i = 0; i < idx.size(); ++i)
          if (idx[i] >= nv)
            bad(pwhere, "index " + std::to_string(idx[i]) + " at position " + std::to_string(i) + " is out of range (" +
                            std::to_string(nv) + " vertices)");
      } else {
        idx.resize(nv);
        for (std::uint64_t i = 0; i < nv; ++i) idx[i] = static_cast<std::uint32_t>(i);
      }
      const auto base = static_cast<std::int64_t>(raw.V.size() / 3);
      for (std::uint64_t v = 0; v < nv; ++v) {
        const Eigen::Vector3d q = A * Eigen::Vector3d(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]) + t;
        raw.V.insert(raw.V.end(), q.data(), q.data() + 3);
        if (normals) {
          Eigen::Vector3d w = normal_matrix * Eigen::Vector3d(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]);
          if (w.norm() > 0) w.normalize();
          raw.N.insert(raw.N.end(), w.data(), w.data() + 3);
        }
      }
      const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (mirrored) std::swap(b, c);
        raw.F.push_back({base + a, base + b, base + c});
      };
      // §3.7.2.1 topology: triangles take 3 indices each; strips and fans share corners.
      if (mode == 4) {
        if (idx.size() % 3 != 0)
          warn(options_, path_, "glTF " + pwhere + ": " + std::to_string(idx.size() % 3) + " indices after the last whole triangle ignored");
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
      } else if (mode == 5) {
        for (std::size_t i = 0; i + 2 < idx.size(); ++i)
          if (i % 2 == 0) add(idx[i], idx[i + 1], idx[i + 2]);
          else add(idx[i + 1], idx[i], idx[i + 2]);
      } else {
        for (std::size_t i = 1; i + 1 < idx.size(); ++i) add(idx[0], idx[i], idx[i + 1]);
      }
    }
    if (!normals) raw.N.clear();
    return raw;
  }

  const std::string& path_;
  const ReadOptions& options_;
  Json doc_;
  bool glb_ = false;
  std::optional<std::string_view> bin_;
  std::deque<std::string> owned_;         ///< decoded data URIs and external files (a deque: views stay valid)
  std::vector<std::string_view> buffers_; ///< one per buffers[] entry, byteLength long
  std::uint64_t stored_ = 0;              ///< bytes of all buffers
};

} // namespace

bool looks_like_glb(std::string_view data) { return data.size() >= 4 && u32_at(data.substr(0, 4), 0) == glb_magic; }

ParticleSet read_gltf(const std::string& path, std::string_view data, const ReadOptions& options) {
  Gltf reader(path, options);
  return reader.read(data);
}

} // namespace grainshape::io_detail
