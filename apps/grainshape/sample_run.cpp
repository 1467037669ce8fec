#include "sample_run.h"

#include "commands.h"

#include "grainshape/analysis/analyse_sample.h"
#include "grainshape/analysis/ordered_parallel.h"
#include "grainshape/core/exceptions.h"

#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace grainshape::cli {

using Json = nlohmann::ordered_json;

std::string JsonlLog::key_string(const std::string& source, const std::string& name, const std::string& hash) {
  return source + '\x1f' + name + '\x1f' + hash;
}

JsonlLog::JsonlLog(const std::string& path, bool resume) : path_(path) {
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IOError(path + ": cannot read the JSONL log: " + std::strerror(errno));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Records of one particle: complete when "parts" of them have been read. Everything after the last
    // complete particle is cut off (a line torn by a kill, or the first components of a repaired one).
    std::size_t keep = 0, pos = 0;
    std::string pending_key;
    std::vector<Json> pending;
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) break; // torn last line
      Json record;
      try {
        record = Json::parse(text.begin() + static_cast<std::ptrdiff_t>(pos), text.begin() + static_cast<std::ptrdiff_t>(end));
      } catch (const std::exception&) {
        break;
      }
      pos = end + 1;
      if (!record.is_object() || !record.contains("key") || !record["key"].is_object()) break;
      const Json k = record["key"];
      const std::string ks = key_string(k.value("source", ""), k.value("name", ""), k.value("hash", ""));
      const std::size_t parts = k.value("parts", std::size_t{1});
      if (ks != pending_key) {
        pending.clear();
        pending_key = ks;
      }
      record.erase("key");
      pending.push_back(std::move(record));
      if (pending.size() == parts) {
        done_[ks] = std::move(pending);
        resumed_ += parts;
        pending.clear();
        pending_key.clear();
        keep = pos;
      }
    }
    if (keep < text.size()) std::filesystem::resize_file(path, keep, ec);
    if (ec) throw IOError(path + ": cannot cut the incomplete tail of the JSONL log: " + ec.message());
    out_ = std::fopen(path.c_str(), "ab");
  } else {
    out_ = std::fopen(path.c_str(), "wb");
  }
  if (!out_) throw IOError(path + ": cannot write the JSONL log: " + std::strerror(errno));
}

JsonlLog::~JsonlLog() {
  if (out_) std::fclose(out_);
}

const std::vector<Json>* JsonlLog::done(const std::string& key) const {
  const auto it = done_.find(key);
  return it == done_.end() ? nullptr : &it->second;
}

void JsonlLog::append(const Json& key, const std::vector<Json>& entries) {
  std::string lines;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    Json record;
    record["key"] = key;
    record["key"]["part"] = k;
    record["key"]["parts"] = entries.size();
    for (auto it = entries[k].begin(); it != entries[k].end(); ++it) record[it.key()] = it.value();
    lines += record.dump(-1, ' ', false, Json::error_handler_t::replace) + '\n';
  }
  if (std::fwrite(lines.data(), 1, lines.size(), out_) != lines.size() || std::fflush(out_) != 0)
    throw IOError(path_ + ": cannot write the JSONL log: " + std::strerror(errno));
}

Progress::Progress(bool enabled)
    : enabled_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

namespace {
std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}
} // namespace

void Progress::tick(const std::string& source, std::size_t n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const std::size_t total = total_.load(), done = done_.load();
  if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double t = elapsed();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0;
  const double eta = rate > 0 && total > done ? static_cast<double>(total - done) / rate : 0;
  const int width = 24;
  const int filled = total ? static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total)) : 0;
  std::ostringstream line;
  line << "\r[" << std::string(static_cast<std::size_t>(std::min(filled, width)), '#')
       << std::string(static_cast<std::size_t>(width - std::min(filled, width)), '.') << "] " << done << '/' << total
       << "  " << static_cast<int>(rate * 10 + 0.5) / 10.0 << "/s  " << clock_text(t) << " ETA " << clock_text(eta)
       << "  " << std::filesystem::path(source).filename().string() << "\x1b[K";
  std::cerr << line.str() << std::flush;
  shown_ = true;
}

void Progress::clear() {
  if (enabled_ && shown_) std::cerr << "\r\x1b[K" << std::flush;
  shown_ = false;
}

void add_run_options(CLI::App* cmd, RunOptions& o) {
  cmd->add_option(
         "--jobs,-j", o.jobs,
         "Particles processed in parallel (default 0 = every core; 1 = serial); output identical for any value")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--jsonl", o.jsonl_path,
                  "Append one JSON object per particle to this file as each finishes (in input order), with its key");
  cmd->add_flag("--resume", o.resume,
                "With --jsonl: keep the particles an earlier run of the same command already wrote and do the rest");
  cmd->add_flag("--quiet,-q", o.quiet, "No progress bar, per-particle or summary lines (warnings and errors still)");
  cmd->add_flag("--verbose,-v", o.verbose, "A line per particle even for large runs");
}

std::vector<RunItem> load_run_items(const std::string& path, const InputOptions& options) {
  LoadedInput input = load_input(path, options);
  std::vector<RunItem> items(input.particles.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].particle = std::move(input.particles[i]);
    if (i < input.info.size()) {
      items[i].info = std::move(input.info[i]);
      items[i].info_key = input.info_key;
    }
  }
  return items;
}

ParticleRun::ParticleRun(const RunOptions& options, std::size_t inputs)
    : options_(options), inputs_(inputs), progress_(!options.quiet) {
  if (!options.jsonl_path.empty()) log_.emplace(options.jsonl_path, options.resume);
}

void ParticleRun::error(const std::string& message) {
  progress_.clear();
  report_error(message);
}

void ParticleRun::run(const std::vector<std::string>& files, const RunLoader& load,
                      const std::function<void(RunItem&)>& work, const std::function<void(RunItem&)>& deliver) {
  std::size_t next_file = 0, ordinal = 0, particles = 0;
  std::deque<RunItem> pending; // the particles of the input being read, not yet handed to the pipeline
  auto restore = [&](RunItem& it) {
    if (!log_) return;
    const Json& k = it.key;
    if (const auto* records = log_->done(JsonlLog::key_string(
            k.value("source", std::string()), k.value("name", std::string()), k.value("hash", std::string())))) {
      it.rows = *records;
      it.restored = true;
      if (!keep_geometry_) {
        it.particle.mesh = Mesh{};
        it.clump = Clump{};
      }
    }
  };
  // Inputs are read in the pipeline's serial first stage, one at a time, when the previous one's
  // particles have all entered the pipeline: an input (a labelled image) is read once, and only its
  // particles and those in flight are held.
  auto next = [&]() -> std::optional<RunItem> {
    while (pending.empty()) {
      if (next_file >= files.size()) return std::nullopt;
      const std::string& path = files[next_file++];
      RunItem failed;
      failed.source = path;
      failed.key = Json{{"source", path}, {"name", ""}, {"hash", ""}};
      restore(failed); // an input that failed in an earlier run is not read again
      if (failed.restored) {
        failed.source_error = failed.rows.empty() ? std::string() : failed.rows.front().value("source_error", "");
        failed.ordinal = ordinal++;
        return failed;
      }
      std::vector<RunItem> items;
      try {
        items = load(path);
        if (items.empty()) throw InvalidInputError(path + ": no particles");
      } catch (const std::exception& e) {
        failed.source_error = with_source(path, e.what());
        failed.rows = {Json{{"source_error", failed.source_error}}};
        failed.ordinal = ordinal++;
        return failed;
      }
      const std::size_t n = items.size();
      const bool line = !options_.quiet && (options_.verbose || (n <= few_ && inputs_ <= few_));
      if (!line) suppressed_ = true;
      progress_.add_total(n);
      for (std::size_t i = 0; i < n; ++i) {
        RunItem& it = items[i];
        it.ordinal = ordinal++;
        it.particle_number = particles++;
        it.source = path;
        it.index = i;
        it.count = n;
        it.line = line;
        if (it.key.is_null())
          it.key = Json{{"source", path}, {"name", it.particle.name}, {"hash", geometry_hash(it.particle.mesh)}};
        restore(it);
        pending.push_back(std::move(it));
      }
    }
    RunItem it = std::move(pending.front());
    pending.pop_front();
    return it;
  };
  run_in_order<RunItem>(
      options_.jobs, next,
      [&](RunItem& it) {
        if (it.restored || !it.source_error.empty()) return;
        work(it);
        if (!keep_geometry_) it.particle.mesh = Mesh{}; // dropped once its rows are made
      },
      [&](RunItem&& it) {
        if (!it.restored) {
          if (!it.source_error.empty()) error(it.source_error);
          if (log_) log_->append(it.key, it.rows);
        }
        deliver(it);
        if (it.source_error.empty()) progress_.tick(it.source);
      });
}

void ParticleRun::finish(const char* verb, std::size_t particles, std::size_t failed, std::size_t unread) {
  progress_.clear();
  if (options_.quiet || !suppressed_) return;
  std::ostringstream s;
  s << "grainshape: " << verb << ' ' << particles << (particles == 1 ? " particle" : " particles") << " from "
    << inputs_ << (inputs_ == 1 ? " input" : " inputs") << " in " << number(progress_.elapsed()) << " s";
  if (log_ && log_->resumed() > 0) s << " (" << log_->resumed() << " resumed from " << options_.jsonl_path << ")";
  s << ": " << (particles - failed) << " ok, " << failed << " failed";
  if (unread > 0) s << "; " << unread << (unread == 1 ? " input" : " inputs") << " could not be read";
  s << '\n';
  std::cerr << s.str();
}

bool write_text_atomic(const std::string& path, const std::string& text) {
  // Only a regular file (or a new one) is replaced by rename: /dev/null, /dev/stdout or a FIFO is written
  // in place, never turned into a regular file.
  std::error_code sec;
  const auto st = std::filesystem::status(path, sec);
  if (!sec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.flush();
    return static_cast<bool>(out);
  }
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    errno = EACCES;
    return false;
  }
  return true;
}

} // namespace grainshape::cli
