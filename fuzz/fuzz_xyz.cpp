// libFuzzer harness: XYZ point clouds through grainshape::imaging::read_point_cloud (path-based: the
// input is written to a temporary .xyz file), with automatic and explicit normal columns.
#include "fuzz_common.h"
#include "grainshape/imaging/point_cloud_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grainshape::imaging;
  const std::string path = fuzz::write_input("in.xyz", data, size);
  fuzz::expect_read_or_error(path, [&] { read_point_cloud(path); });
  PointCloudReadOptions columns;
  columns.xyz_normals = XyzNormals::Columns;
  columns.normal_column = 3;
  fuzz::expect_read_or_error(path, [&] { read_point_cloud(path, columns); });
  return 0;
}
