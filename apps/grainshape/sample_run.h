#pragma once
/// \file sample_run.h
/// What a run over many particles needs besides the analyses: the JSONL log of finished particles (append
/// and flush per particle; on --resume, read it back, cut a torn or incomplete tail, and say which
/// particles are done), the progress bar, and atomic writes of the final files.

#include "inputs.h"

#include "grainshape/clump/clump.h"
#include "grainshape/core/mesh.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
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
  /// Counted by the pipeline's input stage (totals, restored particles) and output stage (two threads).
  std::atomic<std::size_t> total_{0}, done_{0};
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// The options of a run over many particles that clump, export and fidelity share with info and
/// characterise (docs/cli.md, "Runs over many particles").
struct RunOptions {
  int jobs = 0;           ///< --jobs: particles in parallel; 0 = every core, 1 = serial
  std::string jsonl_path; ///< --jsonl: one JSON object per particle, appended as each finishes
  bool resume = false;    ///< --resume: skip the particles jsonl_path already holds
  bool quiet = false;     ///< --quiet: no progress bar, per-particle or summary lines
  bool verbose = false;   ///< --verbose: the per-particle lines even for large runs
};

/// Registers --jobs/-j, --jsonl, --resume, --quiet/-q and --verbose/-v on `cmd`.
void add_run_options(CLI::App* cmd, RunOptions& options);

/// One item of a run: a particle (or, for export, a clump file) with its key, or an input that could
/// not be read. The command's `work` fills `rows` (one JSON object per particle, written to the JSONL
/// log as one record); restored items come with the rows an earlier run logged.
struct RunItem {
  std::size_t ordinal = 0;         ///< 0-based over the run: inputs in order, particles in order
  std::size_t particle_number = 0; ///< 0-based among the run's particles (unreadable inputs not counted)
  std::string source;              ///< the input path
  std::size_t index = 0;           ///< the particle's index in its input
  std::size_t count = 1;           ///< particles in that input
  Particle particle;               ///< its mesh is released after `work`
  bool is_clump = false;           ///< a clump file (export): `clump` instead of `particle`
  Clump clump;
  nlohmann::ordered_json info; ///< provenance of image/tet-mesh/point-cloud particles (null for meshes)
  std::string info_key;        ///< "image", "tet_mesh", "point_cloud"; empty for meshes
  nlohmann::ordered_json key;  ///< {"source", "name", "hash"}
  std::string source_error;    ///< the input could not be read: no particle, no work
  bool restored = false;       ///< rows come from the JSONL log of an earlier run
  bool line = true;            ///< print its per-particle line (ParticleRun decides per input)
  std::vector<nlohmann::ordered_json> rows;
};

/// Reads one input into items (particles or clumps, keys unset); throws as load_input.
using RunLoader = std::function<std::vector<RunItem>(const std::string& path)>;

/// The items of load_input (inputs.h): one per particle, with its info entry.
std::vector<RunItem> load_run_items(const std::string& path, const InputOptions& options);

/// A run over the particles of `files`, as info/characterise run (info_command.cpp): inputs read one
/// after another, in the ordered parallel pipeline of the analysis module (ordered_parallel.h), so rows
/// are delivered in input order and are the same for every --jobs; the JSONL log written and, with
/// --resume, read back; the progress bar; the summary line.
class ParticleRun {
public:
  /// 	hrow IOError when the JSONL log cannot be opened.
  ParticleRun(const RunOptions& options, std::size_t inputs);
  /// For every item of every input: work(item) on the pool unless the log already holds it (restored),
  /// then deliver(item) serially, in input order, restored and new alike, after the item is logged.
  /// An input that cannot be read is an item with source_error (logged too, so a resumed run reports it
  /// without reading it again). 	hrow IOError when the log cannot be written.
  void run(const std::vector<std::string>& files, const RunLoader& load, const std::function<void(RunItem&)>& work,
           const std::function<void(RunItem&)>& deliver);
  Progress& progress() { return progress_; }
  /// Keep each item's mesh (or clump) after `work` and for restored items, for a command that writes all
  /// of them at the end (export's one batch file).
  void keep_geometry(bool keep) { keep_geometry_ = keep; }
  /// Erases the progress bar, then prints "grainshape: message".
  void error(const std::string& message);
  /// The one summary line of a run whose per-particle lines were not shown: "grainshape: <verb> N
  /// particles from M inputs in T s (R resumed from LOG): K ok, F failed; U inputs could not be read".
  void finish(const char* verb, std::size_t particles, std::size_t failed, std::size_t unread);

private:
  const RunOptions& options_;
  std::size_t inputs_;
  std::optional<JsonlLog> log_;
  Progress progress_;
  bool suppressed_ = false, keep_geometry_ = false;
  static constexpr std::size_t few_ = 20; ///< up to this many particles (and inputs), a line per particle
};

/// Writes `text` to a temporary file beside `path` and renames it over `path`, so a reader (or a killed
/// run) never sees a half-written file. False when it cannot.
bool write_text_atomic(const std::string& path, const std::string& text);

} // namespace grainshape::cli
