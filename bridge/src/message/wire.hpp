#pragma once
// Little-endian byte writer and bounds-checked reader for headers and control-message bodies.
// The reader never reads past its span and never allocates more than it has checked is present.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge::wire {

static_assert(std::endian::native == std::endian::little,
              "the bridge maps wire arrays (little-endian float64) onto memory: little-endian hosts only");

/// Longest string in a control message body (code names, units, reasons).
inline constexpr std::size_t max_string_bytes = 4096;

class Writer {
 public:
  void u8(std::uint8_t v) { put(&v, 1); }
  void u16(std::uint16_t v) { put(&v, 2); }
  void u32(std::uint32_t v) { put(&v, 4); }
  void u64(std::uint64_t v) { put(&v, 8); }
  void f64(double v) { put(&v, 8); }
  /// u16 length + UTF-8 bytes; longer strings are cut at max_string_bytes.
  void str(std::string_view s);
  [[nodiscard]] std::vector<std::byte>& bytes() noexcept { return out_; }
  [[nodiscard]] std::vector<std::byte> take() noexcept { return std::move(out_); }

 private:
  void put(const void* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = out_.size();
    out_.resize(at + n);
    std::memcpy(out_.data() + at, p, n);
  }
  std::vector<std::byte> out_;
};

/// Reads a body; every failure throws BridgeError{malformed_message} naming `what` and the offset.
class Reader {
 public:
  Reader(std::span<const std::byte> in, std::string_view what) : in_(in), what_(what) {}
  std::uint8_t u8() { return get<std::uint8_t>(); }
  std::uint16_t u16() { return get<std::uint16_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  double f64() { return get<double>(); }
  std::string str();
  /// A u16 count of items that each take at least `min_item_bytes`: checked against what is left
  /// before the caller reserves anything.
  std::size_t count(std::size_t min_item_bytes);
  [[nodiscard]] std::size_t remaining() const noexcept { return in_.size() - pos_; }
  /// Throws unless the whole body was consumed (trailing bytes are an error in version 1).
  void finish() const;
  [[noreturn]] void fail(std::string_view problem) const;

 private:
  template <class T>
  T get() {
    if (remaining() < sizeof(T)) fail("body ends early");
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::span<const std::byte> in_;
  std::size_t pos_ = 0;
  std::string_view what_;
};

}  // namespace kiln::bridge::wire
