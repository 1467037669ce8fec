// libFuzzer harness: PLY (ASCII and binary). read_ply in memory (as read_mesh calls it), then the
// path-based read_ply_vertices and ply_face_count on the same bytes written to a temporary .ply file.
#include "fuzz_common.h"
#include "internal/io_detail.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape;
  if (size == 0) return 0; // read_mesh refuses empty files before choosing a reader
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  ReadOptions options;
  options.keep_normals = true;
  options.warnings = &warnings;
  const std::string mem_path = "fuzz/in.ply";
  fuzz::expect_read_or_error(mem_path, [&] { io_detail::read_ply(mem_path, bytes, options); });
  const std::string path = fuzz::write_input("in.ply", data, size);
  fuzz::expect_read_or_error(path, [&] { read_ply_vertices(path); });
  fuzz::expect_read_or_error(path, [&] { ply_face_count(path); });
  return 0;
}
