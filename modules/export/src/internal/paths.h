#pragma once
#include <string>
namespace grainshape::internal {
/// `path` for a single item, otherwise `<stem>_<index+1><ext>` next to it.
std::string numbered_path(const std::string& path, std::size_t index, std::size_t count);
/// Create a directory and its parents. \throw IOError.
void make_directories(const std::string& dir);
} // namespace grainshape::internal
