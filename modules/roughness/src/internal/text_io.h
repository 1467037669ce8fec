#pragma once
// Helpers shared by the roughness readers: whole-file reads, number parsing, error messages that start
// with the file name.
#include "grainshape/core/exceptions.h"

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace grainshape::roughness::internal {

/// The file's bytes. \throw IOError "<path>: cannot open (<reason>)" / "<path>: read error".
std::string read_file(const std::string& path);
/// Writes bytes. \throw IOError on failure.
void write_file(const std::string& path, const std::string& bytes);

/// "<path>: <problem>" as an IOError; control bytes in `problem` (quoted file text) become '?', and it is cut
/// at 400 characters, so the message is one line.
[[noreturn]] void fail(const std::string& path, const std::string& problem);

/// Splits text into lines (LF or CRLF); a final line without newline is kept.
std::vector<std::string_view> split_lines(std::string_view text);

/// Trims ASCII white space at both ends.
std::string_view trim(std::string_view s);

/// Parses the whole of s as a double ("nan"/"NaN" allowed, giving NaN). False if s is not a number.
bool parse_double(std::string_view s, double& out);

/// Splits one line at commas, semicolons, tabs or runs of spaces; empty fields are kept for commas and
/// semicolons (so "1,,2" has three fields, the middle one empty).
std::vector<std::string_view> split_fields(std::string_view line);

/// Lower-case extension without the dot ("x3p"), empty if none.
std::string extension(const std::string& path);

} // namespace grainshape::roughness::internal
