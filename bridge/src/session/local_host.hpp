#pragma once
#include <unistd.h>

#include <array>
#include <cstdint>
#include <string>

namespace kiln::bridge::detail {

inline std::string host_name() {
  std::array<char, 256> buf{};
  if (::gethostname(buf.data(), buf.size() - 1) != 0) return "?";
  return buf.data();
}

inline std::uint32_t process_id() { return static_cast<std::uint32_t>(::getpid()); }

}  // namespace kiln::bridge::detail
