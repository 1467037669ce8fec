#include "sample_run.h"

#include "grainshape/core/exceptions.h"

#include <cerrno>
#include <cstring>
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
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double t = elapsed();
  const double rate = t > 0 ? static_cast<double>(done_) / t : 0;
  const double eta = rate > 0 && total_ > done_ ? static_cast<double>(total_ - done_) / rate : 0;
  const int width = 24;
  const int filled = total_ ? static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(total_)) : 0;
  std::ostringstream line;
  line << "\r[" << std::string(static_cast<std::size_t>(std::min(filled, width)), '#')
       << std::string(static_cast<std::size_t>(width - std::min(filled, width)), '.') << "] " << done_ << '/' << total_
       << "  " << static_cast<int>(rate * 10 + 0.5) / 10.0 << "/s  " << clock_text(t) << " ETA " << clock_text(eta)
       << "  " << std::filesystem::path(source).filename().string() << "\x1b[K";
  std::cerr << line.str() << std::flush;
  shown_ = true;
}

void Progress::clear() {
  if (enabled_ && shown_) std::cerr << "\r\x1b[K" << std::flush;
  shown_ = false;
}

bool write_text_atomic(const std::string& path, const std::string& text) {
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
