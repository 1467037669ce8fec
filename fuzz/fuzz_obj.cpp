// libFuzzer harness: Wavefront OBJ through io_detail::read_obj, in memory, as read_mesh (one mesh) and
// as read_particles (one particle per o/g group) call it.
#include "fuzz_common.h"
#include "internal/io_detail.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape;
  if (size == 0) return 0; // read_mesh refuses empty files before choosing a reader
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz/in.obj";
  std::vector<std::string> warnings;
  ReadOptions options;
  options.keep_normals = true;
  options.warnings = &warnings;
  fuzz::expect_read_or_error(path, [&] { io_detail::read_obj(path, bytes, options, false); });
  fuzz::expect_read_or_error(path, [&] { io_detail::read_obj(path, bytes, options, true); });
  return 0;
}
