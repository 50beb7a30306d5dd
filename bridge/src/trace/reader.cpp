#include <cstring>

#include <fmt/format.h>

#include "kiln/bridge/trace.hpp"
#include "trace/recorder.hpp"

namespace kiln::bridge {

namespace {

h5::File open_trace(const std::filesystem::path& file) {
  try {
    auto f = h5::File::open_read(file);
    if (f.root().string_attribute("format") != trace::format_name) throw std::runtime_error("not a kiln bridge trace");
    if (f.root().int_attribute("format_version") != trace::format_version)
      throw std::runtime_error(fmt::format("trace format version {}, this build reads {}",
                                           f.root().int_attribute("format_version"), trace::format_version));
    return f;
  } catch (const BridgeError&) {
    throw;
  } catch (const std::exception& e) {
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("trace '{}': {}", file.string(), e.what()));
  }
}

std::vector<std::byte> as_bytes(const std::vector<std::uint8_t>& v) {
  std::vector<std::byte> out(v.size());
  if (!v.empty()) std::memcpy(out.data(), v.data(), v.size());
  return out;
}

}  // namespace

TraceInfo read_trace_info(const std::filesystem::path& file) {
  auto f = open_trace(file);
  TraceInfo info;
  info.recorded_by = f.root().string_attribute("recorded_by") == "fluid" ? Role::fluid : Role::controller;
  info.code_name = f.root().string_attribute("code_name");
  info.endpoint = f.root().string_attribute("endpoint");
  info.messages = f.root().read_ints("index").size() / trace::index_columns;
  return info;
}

std::vector<TraceRecord> read_trace(const std::filesystem::path& file) {
  auto f = open_trace(file);
  const auto index = f.root().read_ints("index");
  std::vector<TraceRecord> out;
  out.reserve(index.size() / trace::index_columns);
  for (std::size_t r = 0; r + trace::index_columns <= index.size(); r += trace::index_columns) {
    const auto offset = static_cast<std::size_t>(index[r + 2]);
    const auto header_bytes = static_cast<std::size_t>(index[r + 3]);
    const auto payload_bytes = static_cast<std::size_t>(index[r + 4]);
    TraceRecord rec;
    rec.sent_by_recorder = index[r] == static_cast<std::int64_t>(trace::Direction::sent);
    rec.time_ns = index[r + 1];
    rec.session_peer = index[r + 5] == 0;
    rec.header = as_bytes(f.root().read_bytes("bytes", offset, header_bytes));
    rec.payload = as_bytes(f.root().read_bytes("bytes", offset + header_bytes, payload_bytes));
    out.push_back(std::move(rec));
  }
  return out;
}

}  // namespace kiln::bridge
