#include "commands.h"

#include <cstdio>
#include <fstream>
#include <iostream>

#ifndef GRAINSHAPE_VERSION
#define GRAINSHAPE_VERSION "unknown"
#endif

namespace grainshape::cli {

const char* version() { return GRAINSHAPE_VERSION; }

std::string with_source(const std::string& source, const std::string& message) {
  if (source.empty() || message.find(source) != std::string::npos) return message;
  return source + ": " + message;
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out << text;
  out.flush();
  return static_cast<bool>(out);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void report_error(const std::string& message) { std::cerr << "grainshape: " << message << '\n'; }

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

} // namespace grainshape::cli
