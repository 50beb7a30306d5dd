#pragma once
// Trace recording as a plug-in of a session. The protocol library itself writes no files: a
// session whose settings name a trace file asks its TraceOpener for a sink and hands it every
// message it sends and receives. kiln's HDF5 recorder (PROTOCOL.md section 10) lives in the
// optional kiln_bridge_trace library (kiln::bridge::hdf5_trace_opener() in kiln/bridge/trace.hpp),
// so libkiln_bridge needs no HDF5.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string_view>

namespace kiln::bridge {

enum class Role : std::uint8_t;

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// One message: `sent` by this side (else received); `session_peer` false for another peer's.
  virtual void record(bool sent, bool session_peer, std::span<const std::byte> header,
                      std::span<const std::byte> payload) = 0;
  /// Makes everything recorded so far durable (the process may be killed afterwards).
  virtual void flush() = 0;
};

/// Opens the sink for `file`; throws on failure (the session reports bad_settings).
using TraceOpener = std::function<std::unique_ptr<TraceSink>(const std::filesystem::path& file, Role recorded_by,
                                                             std::string_view code_name, std::string_view endpoint)>;

}  // namespace kiln::bridge
