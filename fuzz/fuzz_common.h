// Shared pieces of the libFuzzer harnesses (fuzz/README in docs/core.md, "Fuzzing").
// Contract under test: any input either reads or throws grainshape::Error whose one-line message starts
// with "<path>: ". NotCoreGeometry (glTF/3MF input that read_mesh hands to assimp) is also a normal
// outcome. Any other exception escaping, a crash, a sanitizer report, a hang or an allocation above
// -rss_limit_mb / -malloc_limit_mb is a finding.
#pragma once

#include "grainshape/core/exceptions.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>
#include <unistd.h>

namespace fuzz {

/// A private folder for the files a harness writes (in /dev/shm when it exists: no disk I/O).
inline const std::string& temp_dir() {
  static const std::string dir = [] {
    std::string templ = (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + std::string("/grainshape-fuzz-XXXXXX");
    if (mkdtemp(templ.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    return templ;
  }();
  return dir;
}

/// Writes the input to `<temp_dir>/<name>` and returns the path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = temp_dir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

/// The message of a grainshape::Error must start with "<path>: " and be one line.
inline void check_message(const grainshape::Error& e, const std::string& path) {
  const std::string_view m = e.what();
  if (m.substr(0, path.size() + 2) != path + ": " || m.find('\n') != std::string_view::npos) {
    std::fprintf(stderr, "FINDING: error message does not start with '%s: ' or spans lines: %s\n", path.c_str(), e.what());
    std::abort();
  }
}

/// Runs `body`, accepting a grainshape::Error that names `path` (and, with Extra, the exception type
/// `Extra` as well); everything else propagates to libFuzzer as a crash.
template <class Extra = void, class F>
void expect_read_or_error(const std::string& path, F&& body) {
  try {
    body();
  } catch (const grainshape::Error& e) {
    check_message(e, path);
  } catch (const std::exception& e) {
    if constexpr (!std::is_void_v<Extra>) {
      if (dynamic_cast<const Extra*>(&e) != nullptr) return;
    }
    std::fprintf(stderr, "FINDING: %s escaped the reader (read_mesh would report \"unexpected error\"): %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  }
}

} // namespace fuzz
