#include "internal/reader_util.h"

#include "internal/text_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace grainshape::roughness::internal {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
} // namespace

std::size_t select_channel(const std::string& path, const std::vector<std::string>& names, const std::string& wanted,
                           std::size_t fallback) {
  if (names.empty()) fail(path, "no data channel in the file");
  if (wanted.empty()) return std::min(fallback, names.size() - 1);
  if (std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); }) && wanted.size() < 9) {
    const std::size_t k = std::stoul(wanted);
    if (k < names.size()) return k;
  } else {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (lower(names[k]) == lower(wanted)) return k;
  }
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k) list += (k ? ", " : "") + std::to_string(k) + " " + names[k];
  fail(path, "no channel '" + wanted + "' (channels: " + list + ")");
}

HeightMap grid_from_values(const std::string& path, std::vector<double>&& values, long long rows, long long cols,
                           double dx, double dy) {
  HeightMap m;
  m.z = Eigen::Map<const HeightGrid>(values.data(), rows, cols);
  long long invalid = 0;
  for (double v : values) invalid += std::isfinite(v) ? 0 : 1;
  if (invalid == rows * cols) fail(path, "no valid points");
  if (invalid > 0) {
    m.valid.resize(rows, cols);
    for (long long i = 0; i < rows; ++i)
      for (long long j = 0; j < cols; ++j) m.valid(i, j) = std::isfinite(m.z(i, j));
  }
  m.dx = dx;
  m.dy = dy;
  m.units = "m";
  return m;
}

void check_grid_size(const std::string& path, long long rows, long long cols) {
  if (rows < 1 || cols < 1 || rows > 1000000 || cols > 1000000 || rows * cols > 400000000LL)
    fail(path, "implausible grid size " + std::to_string(cols) + " x " + std::to_string(rows) + " (corrupt header?)");
}

void check_step(const std::string& path, double step, const char* what) {
  if (!std::isfinite(step) || !(step > 0)) fail(path, std::string(what) + " is zero, negative or not a number");
}

std::string iso8601_date(const std::string& text) {
  if (text.size() >= 19 && text[4] == '-' && text[7] == '-' && text[10] == 'T') return text.substr(0, 19);
  static const char* const months[] = {"jan", "feb", "mar", "apr", "may", "jun",
                                       "jul", "aug", "sep", "oct", "nov", "dec"};
  int year = -1, month = -1, day = -1, hour = 0, minute = 0, second = 0;
  bool pm = false, am = false;
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < text.size();) {
    while (i < text.size() && (text[i] == ' ' || text[i] == ',')) ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != ',') ++j;
    if (j > i) tokens.push_back(lower(text.substr(i, j - i)));
    i = j;
  }
  const auto all_digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 4 &&
           std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  bool month_named = false;
  for (const std::string& t : tokens) {
    if (t == "pm") pm = true;
    else if (t == "am") am = true;
    else if (t.find(':') != std::string::npos) {
      if (std::sscanf(t.c_str(), "%d:%d:%d", &hour, &minute, &second) < 2) return "";
    } else if (t.find('/') != std::string::npos) {
      if (std::sscanf(t.c_str(), "%d/%d/%d", &month, &day, &year) != 3) return "";
    } else if (const auto it = std::find_if(std::begin(months), std::end(months),
                                            [&](const char* m) { return t.size() >= 3 && t.compare(0, 3, m) == 0; });
               it != std::end(months)) {
      month = static_cast<int>(it - std::begin(months)) + 1;
      month_named = true;
    } else if (all_digits(t)) {
      const int v = std::stoi(t);
      if (t.size() == 4) year = v;
      else if (month_named && day < 0) day = v;
    }
  }
  if (pm && hour < 12) hour += 12;
  if (am && hour == 12) hour = 0;
  if (year < 1900 || year > 2200 || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 ||
      minute < 0 || minute > 59 || second < 0 || second > 60)
    return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", year, month, day, hour, minute, second);
  return buf;
}

std::string latin1_to_utf8(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

} // namespace grainshape::roughness::internal
