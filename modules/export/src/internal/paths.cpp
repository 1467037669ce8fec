#include "internal/paths.h"

#include "grainshape/core/exceptions.h"

#include <filesystem>

namespace grainshape::internal {

std::string numbered_path(const std::string& path, std::size_t index, std::size_t count) {
  if (count == 1) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_" + std::to_string(index + 1) + p.extension().string())).string();
}

void make_directories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create directory (" + ec.message() + ")");
}

} // namespace grainshape::internal
