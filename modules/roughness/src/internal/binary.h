#pragma once
// Bounds-checked reads of binary instrument files: every read past the end is an IOError
// "<path>: truncated: ..." instead of undefined behaviour, so a cut or corrupt file never crashes a reader.
#include "internal/text_io.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>

namespace grainshape::roughness::internal {

class Bytes {
public:
  Bytes(const std::string& path, const std::string& data) : path_(path), data_(data) {}

  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const char* data() const { return data_.data(); }

  /// Fails unless [offset, offset + n) lies inside the file; `what` names the item for the message.
  void need(std::size_t offset, std::size_t n, const std::string& what) const {
    if (offset > data_.size() || n > data_.size() - offset)
      fail(path_, "truncated: " + what + " needs bytes " + std::to_string(offset) + " to " +
                      std::to_string(offset + n) + ", the file has " + std::to_string(data_.size()));
  }

  template <class T>
  [[nodiscard]] T le(std::size_t offset, const char* what = "header") const {
    need(offset, sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + offset, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) v = byteswap(v);
    return v;
  }
  template <class T>
  [[nodiscard]] T be(std::size_t offset, const char* what = "header") const {
    need(offset, sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + offset, sizeof(T));
    if constexpr (std::endian::native == std::endian::little) v = byteswap(v);
    return v;
  }

  /// A fixed-width text field, cut at its first NUL and trimmed.
  [[nodiscard]] std::string text(std::size_t offset, std::size_t n, const char* what = "header") const {
    need(offset, n, what);
    std::string_view s(data_.data() + offset, n);
    s = s.substr(0, s.find('\0'));
    return std::string(trim(s));
  }

  [[nodiscard]] bool starts_with(std::string_view magic, std::size_t offset = 0) const {
    return data_.size() >= offset + magic.size() && std::string_view(data_).substr(offset, magic.size()) == magic;
  }

private:
  template <class T>
  static T byteswap(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  const std::string& path_;
  const std::string& data_;
};

} // namespace grainshape::roughness::internal
