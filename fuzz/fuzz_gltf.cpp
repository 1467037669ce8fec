// libFuzzer harness: glTF 2.0 (.gltf JSON / .glb binary) through io_detail::read_gltf, in memory.
// The input's path is <temp>/in.glb when it starts with the GLB magic, else <temp>/in.gltf; the folder
// also holds a copy of tests/data/readers/"external buffer.bin" so external_buffer.gltf reads.
#include "fuzz_common.h"
#include "internal/io_detail.h"

#include <filesystem>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::copy_file(GRAINSHAPE_SOURCE_DIR "/tests/data/readers/external buffer.bin", fuzz::temp_dir() + "/external buffer.bin",
                fs::copy_options::overwrite_existing, ec);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = fuzz::temp_dir() + (io_detail::looks_like_glb(bytes) ? "/in.glb" : "/in.gltf");
  std::vector<std::string> warnings;
  ReadOptions options;
  options.keep_normals = true;
  options.warnings = &warnings;
  fuzz::expect_read_or_error<io_detail::NotCoreGeometry>(path, [&] { io_detail::read_gltf(path, bytes, options); });
  for (const auto& w : warnings)
    if (w.rfind(path + ": ", 0) != 0) std::abort();
  return 0;
}
