// libFuzzer harness: 3MF through io_detail::read_3mf, in memory. An input that starts with "PK" is
// read as the zip package itself; any other input is the XML of the 3D model part, which the harness
// stores (uncompressed, valid CRC) as 3D/3dmodel.model in a zip archive first, so that mutations reach
// the XML reader instead of stopping at libzip's CRC check.
#include "fuzz_common.h"
#include "internal/io_detail.h"

#include <zlib.h>

namespace {

void put16(std::string& s, unsigned v) { s += static_cast<char>(v & 0xFF), s += static_cast<char>((v >> 8) & 0xFF); }
void put32(std::string& s, std::uint32_t v) { put16(s, v & 0xFFFF), put16(s, v >> 16); }

/// A zip archive holding one stored entry.
std::string stored_zip(const std::string& name, std::string_view body) {
  const auto crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  const auto size = static_cast<std::uint32_t>(body.size());
  std::string z;
  put32(z, 0x04034b50), put16(z, 20), put16(z, 0), put16(z, 0), put16(z, 0), put16(z, 0x21);
  put32(z, crc), put32(z, size), put32(z, size), put16(z, static_cast<unsigned>(name.size())), put16(z, 0);
  z += name;
  z.append(body);
  const auto central = static_cast<std::uint32_t>(z.size());
  put32(z, 0x02014b50), put16(z, 20), put16(z, 20), put16(z, 0), put16(z, 0), put16(z, 0), put16(z, 0x21);
  put32(z, crc), put32(z, size), put32(z, size), put16(z, static_cast<unsigned>(name.size()));
  put16(z, 0), put16(z, 0), put16(z, 0), put16(z, 0), put32(z, 0), put32(z, 0);
  z += name;
  const auto central_size = static_cast<std::uint32_t>(z.size()) - central;
  put32(z, 0x06054b50), put16(z, 0), put16(z, 0), put16(z, 1), put16(z, 1);
  put32(z, central_size), put32(z, central), put16(z, 0);
  return z;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::string wrapped;
  if (bytes.substr(0, 2) != "PK") {
    wrapped = stored_zip("3D/3dmodel.model", bytes);
    bytes = wrapped;
  }
  const std::string path = "fuzz/in.3mf";
  std::vector<std::string> warnings;
  ReadOptions options;
  options.keep_normals = true;
  options.warnings = &warnings;
  fuzz::expect_read_or_error<io_detail::NotCoreGeometry>(path, [&] { io_detail::read_3mf(path, bytes, options); });
  return 0;
}
