#pragma once
// Record and replay (PROTOCOL.md section 10). Set ControllerSettings::trace or FluidSettings::trace
// to record every message a side sends and receives to an HDF5 file. replay() then plays one role
// of a recorded run against a live program playing the other role: it sends what the recorded
// partner sent, in the recorded causal order, and checks bit for bit that the live side sends what
// was recorded. So each side can be tested alone against a recorded partner.
//
//   kiln-bridge-replay --trace run.h5 --play controller --endpoint ipc://dir/b.sock   # tests a fluid
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "kiln/bridge/error.hpp"
#include "kiln/bridge/settings.hpp"
#include "kiln/bridge/trace_sink.hpp"

namespace kiln::bridge {

/// One recorded message.
struct TraceRecord {
  bool sent_by_recorder = false;  // false: received by the recording side
  bool session_peer = true;       // false: a message from or to another peer (a rejected duplicate)
  std::int64_t time_ns = 0;       // since the recorder started
  std::vector<std::byte> header;
  std::vector<std::byte> payload;
};

struct TraceInfo {
  Role recorded_by = Role::controller;
  std::string code_name;
  std::string endpoint;
  std::size_t messages = 0;
};

/// The HDF5 recorder for ControllerSettings/FluidSettings::trace_opener.
[[nodiscard]] TraceOpener hdf5_trace_opener();

TraceInfo read_trace_info(const std::filesystem::path& file);
/// All records (throws BridgeError{bad_settings} for a file that is not a bridge trace).
std::vector<TraceRecord> read_trace(const std::filesystem::path& file);

struct ReplaySettings {
  std::filesystem::path trace;
  Role play = Role::controller;  // the recorded role to play; the live program plays the other one
  std::string endpoint;          // bind (playing the controller) or connect (playing the fluid)
  double timeout_s = 60.0;       // wait this long for each message the live side should send
  Liveness liveness{0.5, 10.0, 60.0};
  double exit_grace_s = -1.0;
  LogSink log{};
};

struct ReplayReport {
  std::size_t sent = 0;      // recorded messages played
  std::size_t compared = 0;  // live messages that matched the recording
  std::size_t windows = 0;
};

/// Runs the replay to the end. Throws BridgeError{trace_mismatch} at the first live message that
/// differs from the recording (naming the message, the field and the first differing value), and
/// the usual BridgeErrors when the live side fails or stops.
ReplayReport replay(const ReplaySettings& settings);

}  // namespace kiln::bridge
