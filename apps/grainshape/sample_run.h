#pragma once
/// \file sample_run.h
/// What a run over many particles needs besides the analyses: the JSONL log of finished particles (append
/// and flush per particle; on --resume, read it back, cut a torn or incomplete tail, and say which
/// particles are done), the progress bar, and atomic writes of the final files.

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace grainshape::cli {

/// --jsonl PATH [--resume]: one JSON object per line, each with a "key" {"source", "name", "hash", "part",
/// "parts"} first (a particle repaired into k components has k lines, parts = k).
class JsonlLog {
public:
  /// Opens `path` for appending: truncated when !resume; with resume, its complete records are read
  /// and whatever follows the last complete particle (a torn last line, some of a particle's components)
  /// is cut off. \throw IOError when the file cannot be read or written.
  JsonlLog(const std::string& path, bool resume);
  ~JsonlLog();
  JsonlLog(const JsonlLog&) = delete;
  JsonlLog& operator=(const JsonlLog&) = delete;

  /// The records an earlier run wrote for this key (without their "key"), or nullptr.
  [[nodiscard]] const std::vector<nlohmann::ordered_json>* done(const std::string& key) const;
  /// Writes one record per entry (key first, part k of entries.size()) and flushes.
  void append(const nlohmann::ordered_json& key, const std::vector<nlohmann::ordered_json>& entries);
  [[nodiscard]] std::size_t resumed() const { return resumed_; }

  /// The lookup string of a key object.
  static std::string key_string(const std::string& source, const std::string& name, const std::string& hash);

private:
  std::string path_;
  std::FILE* out_ = nullptr;
  std::map<std::string, std::vector<nlohmann::ordered_json>> done_;
  std::size_t resumed_ = 0;
};

/// A one-line progress bar on stderr (a terminal only): particles done, rate, elapsed, ETA, current source.
class Progress {
public:
  explicit Progress(bool enabled);
  void add_total(std::size_t n) { total_ += n; }
  void tick(const std::string& source, std::size_t n = 1);
  /// Erases the bar so that a message can be printed on a clean line (redrawn on the next tick).
  void clear();
  [[nodiscard]] double elapsed() const;
  [[nodiscard]] bool enabled() const { return enabled_; }

private:
  bool enabled_;
  bool shown_ = false;
  std::size_t total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// Writes `text` to a temporary file beside `path` and renames it over `path`, so a reader (or a killed
/// run) never sees a half-written file. False when it cannot.
bool write_text_atomic(const std::string& path, const std::string& text);

} // namespace grainshape::cli
