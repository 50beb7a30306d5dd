#include "trace/recorder.hpp"

#include <array>

namespace kiln::bridge::trace {

namespace {
std::span<const std::uint8_t> as_u8(std::span<const std::byte> b) {
  return {reinterpret_cast<const std::uint8_t*>(b.data()), b.size()};
}
}  // namespace

Recorder::Recorder(const std::filesystem::path& file, Role recorded_by, std::string_view code_name,
                   std::string_view endpoint)
    : file_(h5::File::create(file)), index_(file_.root(), "index", index_columns), bytes_(file_.root(), "bytes") {
  const auto& root = file_.root();
  root.set_attribute("format", format_name);
  root.set_attribute("format_version", format_version);
  root.set_attribute("protocol_version", std::int64_t{protocol_version_max});
  root.set_attribute("recorded_by", recorded_by == Role::controller ? "controller" : "fluid");
  root.set_attribute("code_name", code_name);
  root.set_attribute("endpoint", endpoint);
  h5::set_dataset_attribute(root, "index", "columns", "direction time_ns offset header_bytes payload_bytes peer");
}

void Recorder::record(bool sent, bool session_peer, std::span<const std::byte> header,
                      std::span<const std::byte> payload) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
  const auto d = sent ? Direction::sent : Direction::received;
  const std::array<std::int64_t, index_columns> row{static_cast<std::int64_t>(d),
                                                     static_cast<std::int64_t>(ns),
                                                     static_cast<std::int64_t>(bytes_.size()),
                                                     static_cast<std::int64_t>(header.size()),
                                                     static_cast<std::int64_t>(payload.size()),
                                                     session_peer ? 0 : 1};
  bytes_.append(as_u8(header));
  bytes_.append(as_u8(payload));
  index_.append(row);
  unflushed_ += header.size() + payload.size();
  if (unflushed_ > (std::size_t{64} << 20)) flush();
}

void Recorder::flush() {
  file_.flush();
  unflushed_ = 0;
}

}  // namespace kiln::bridge::trace

namespace kiln::bridge {

TraceOpener hdf5_trace_opener() {
  return [](const std::filesystem::path& file, Role recorded_by, std::string_view code_name, std::string_view endpoint) {
    return std::make_unique<trace::Recorder>(file, recorded_by, code_name, endpoint);
  };
}

}  // namespace kiln::bridge
