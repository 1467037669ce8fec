// Truncated and byte-flipped copies of every instrument sample: read_surface either reads them or throws one
// IOError whose single-line message starts with the copy's path; nothing else escapes, nothing crashes (the
// fuzz harness fuzz/fuzz_surface.cpp runs the same readers under ASan/UBSan with random mutations).
#include "test_util.h"

#include "grainshape/core/exceptions.h"
#include "grainshape/roughness/surface_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace grainshape::roughness;

namespace {

struct Sample {
  std::string path;
  bool text; ///< a text format: a cut at a line end is a valid, smaller file
  /// Cuts at or beyond this size may still read: the rest of the file holds data the reader does not need and
  /// whose layout is not documented (Sensofar's and NanoFocus's intensity images). 0 = the file's size.
  std::size_t complete = 0;
};

std::vector<Sample> samples() {
  std::vector<Sample> s;
  for (const char* n : {"al3d-1.al3d", "tmd-1.tmd", "opdx-3.opdx", "gwyddion-2.62-small.gwy"})
    s.push_back({roughness_test::test_data(std::string("formats/") + n), false});
  s.push_back({roughness_test::test_data("formats/nms-1.nms"), false, 3468 + 2 * 512 * 512});
  for (const char* n : {"hfm-1.hfm", "gwyddion-export-english.txt", "gwyddion-export-german.txt"})
    s.push_back({roughness_test::test_data(std::string("formats/") + n), true});
  for (const char* n : {"di-1.di", "frt-1.frt", "mi-1.mi", "opd-1.opd", "plu-1.plu", "sur-2.sur"}) {
    const std::string p = roughness_test::shared_file(std::string("formats/") + n);
    if (std::filesystem::exists(p))
      s.push_back({p, false, std::string(n) == "plu-1.plu" ? 500 + 8 + 4 * 768 * 576 : 0});
    else WARN(p << " absent: its corruption cases are skipped");
  }
  return s;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Reads `bytes` written to a file with the sample's name; returns "" on success, else the message.
std::string try_read(const std::string& bytes, const std::string& name, const std::string& channel = "") {
  const std::string p = (roughness_test::scratch() / ("cut_" + name)).string();
  {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try {
    (void)read_surface(p, {channel});
    return "";
  } catch (const grainshape::IOError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.rfind(p + ": ", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
    return msg.empty() ? "?" : msg;
  }
}

} // namespace

TEST_CASE("truncated instrument files are IOErrors naming the file", "[roughness][formats][corrupt]") {
  for (const Sample& s : samples()) {
    const std::string bytes = slurp(s.path), name = std::filesystem::path(s.path).filename().string();
    INFO(name);
    for (double f : {0.0, 0.001, 0.01, 0.1, 0.25, 0.5, 0.9}) {
      const std::size_t n = static_cast<std::size_t>(f * static_cast<double>(bytes.size()));
      INFO("cut at byte " << n);
      const std::string msg = try_read(bytes.substr(0, n), name);
      if ((!s.text && n < (s.complete ? s.complete : bytes.size())) || n < 16) CHECK_FALSE(msg.empty());
    }
    for (std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(64), bytes.size() - 1}) {
      INFO("cut at byte " << n);
      (void)try_read(bytes.substr(0, n), name); // read or a clean IOError
    }
  }
}

TEST_CASE("byte-flipped instrument files never escape as other errors", "[roughness][formats][corrupt]") {
  for (const Sample& s : samples()) {
    const std::string bytes = slurp(s.path), name = std::filesystem::path(s.path).filename().string();
    INFO(name);
    // Header bytes (where sizes, offsets and scales live) and a few in the data.
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < 40; ++k) at.push_back((k * 97 + 3) % std::min<std::size_t>(bytes.size(), 4096));
    for (std::size_t k = 1; k < 4; ++k) at.push_back(k * bytes.size() / 4);
    for (std::size_t a : at) {
      for (unsigned char x : {0xFFu, 0x80u}) {
        std::string b = bytes;
        b[a] = static_cast<char>(static_cast<unsigned char>(b[a]) ^ x);
        INFO("byte " << a << " xor " << int(x));
        (void)try_read(b, name);
      }
    }
  }
}

TEST_CASE("an unknown channel names the channels there are", "[roughness][formats][corrupt]") {
  const std::string p = roughness_test::test_data("formats/al3d-1.al3d");
  try {
    (void)read_surface(p, {"Phase"});
    FAIL("no error");
  } catch (const grainshape::IOError& e) {
    CHECK(std::string(e.what()) == p + ": no channel 'Phase' (channels: 0 Depth)");
  }
  CHECK(std::holds_alternative<HeightMap>(read_surface(p, {"0"})));
  CHECK(std::holds_alternative<HeightMap>(read_surface(p, {"depth"})));
}

TEST_CASE("file text quoted in a message cannot break its line", "[roughness][formats][corrupt]") {
  // A corrupt FRT version field holding line feeds (found by fuzz_surface_frt): the message stays one line.
  std::string bytes = "FRTM_GLIDERV\xff\n\n\xff";
  bytes += std::string(40, '\xff');
  const std::string msg = try_read(bytes, "nl.frt");
  CHECK(msg.find("unsupported FRT version") != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
}

TEST_CASE("the fuzzer's findings read or fail cleanly", "[roughness][formats][corrupt]") {
  // tests/data/roughness/fuzz_findings: inputs fuzz_surface_<ext> reported (multi-line messages quoting file
  // text; an X3P whose zip directory claims gigabytes for main.xml, which was allocated before reading).
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(roughness_test::test_data("fuzz_findings"))) {
    const std::string p = e.path().string();
    if (e.path().extension() == ".md") continue;
    INFO(p);
    ++n;
    try {
      (void)read_surface(p);
    } catch (const grainshape::IOError& err) {
      const std::string msg = err.what();
      INFO(msg);
      CHECK(msg.rfind(p + ": ", 0) == 0);
      CHECK(msg.find('\n') == std::string::npos);
    }
  }
  CHECK(n == 8);
}
