#pragma once
// Records every message a side sends or receives to an HDF5 trace (PROTOCOL.md section 10):
//   /index  int64 rows [direction, time_ns, offset, header_bytes, payload_bytes, peer]
//   /bytes  uint8: header frame then payload frame of each message, back to back
// direction 0 = sent by the recording side, 1 = received; peer 0 = the session peer, 1 = another.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>

#include "kiln/bridge/settings.hpp"
#include "kiln/bridge/trace_sink.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::bridge::trace {

inline constexpr std::string_view format_name = "kiln-bridge-trace";
inline constexpr std::int64_t format_version = 1;
inline constexpr std::size_t index_columns = 6;

enum class Direction : std::int64_t { sent = 0, received = 1 };

class Recorder final : public TraceSink {
 public:
  Recorder(const std::filesystem::path& file, Role recorded_by, std::string_view code_name, std::string_view endpoint);
  void record(bool sent, bool session_peer, std::span<const std::byte> header,
              std::span<const std::byte> payload) override;
  /// Makes everything recorded so far readable even if the process is killed later.
  void flush() override;
  [[nodiscard]] std::size_t messages() const noexcept { return index_.rows(); }

 private:
  h5::File file_;
  h5::GrowingIntTable index_;
  h5::GrowingBytes bytes_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::size_t unflushed_ = 0;
};

}  // namespace kiln::bridge::trace
