// libFuzzer harness: the height-data readers through grainshape::roughness::read_surface (path-based: the
// input is written to a temporary file named in.<FUZZ_SURFACE_EXT>, so the formats without a signature reach
// their reader by extension), with the default channel and with channel "1". One executable per format
// (fuzz_surface_<ext>, built by fuzz/CMakeLists.txt), each seeded with that format's samples by fuzz/run.sh.
#include "fuzz_common.h"
#include "grainshape/roughness/surface_io.h"

#ifndef FUZZ_SURFACE_EXT
#error "define FUZZ_SURFACE_EXT, e.g. \"al3d\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape::roughness;
  const std::string path = fuzz::write_input(std::string("in.") + FUZZ_SURFACE_EXT, data, size);
  fuzz::expect_read_or_error(path, [&] { (void)read_surface(path); });
  fuzz::expect_read_or_error(path, [&] { (void)read_surface(path, {"1"}); });
  return 0;
}
