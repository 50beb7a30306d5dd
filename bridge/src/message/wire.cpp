#include "message/wire.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace kiln::bridge::wire {

void Writer::str(std::string_view s) {
  const auto n = std::min(s.size(), max_string_bytes);
  u16(static_cast<std::uint16_t>(n));
  put(s.data(), n);
}

std::string Reader::str() {
  const std::size_t n = u16();
  if (n > max_string_bytes) fail(fmt::format("string of {} bytes exceeds {}", n, max_string_bytes));
  if (n > remaining()) fail(fmt::format("string of {} bytes but {} left", n, remaining()));
  std::string s(reinterpret_cast<const char*>(in_.data() + pos_), n);
  pos_ += n;
  return s;
}

std::size_t Reader::count(std::size_t min_item_bytes) {
  const std::size_t n = u16();
  if (n * std::max<std::size_t>(min_item_bytes, 1) > remaining())
    fail(fmt::format("count {} of items of at least {} bytes but {} bytes left", n, min_item_bytes, remaining()));
  return n;
}

void Reader::finish() const {
  if (remaining() != 0) fail(fmt::format("{} trailing bytes", remaining()));
}

void Reader::fail(std::string_view problem) const {
  throw BridgeError(ErrorCode::malformed_message, "",
                    fmt::format("{} body: {} (at byte {} of {})", what_, problem, pos_, in_.size()));
}

}  // namespace kiln::bridge::wire
