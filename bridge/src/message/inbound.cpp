#include "message/inbound.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace kiln::bridge::wire {

namespace {

[[noreturn]] void bad_array(const std::string& what) { throw BridgeError(ErrorCode::bad_array, "", what); }
[[noreturn]] void bad_cells(const std::string& what) { throw BridgeError(ErrorCode::bad_cells, "", what); }

bool finite_all(std::span<const double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// A view of the payload as doubles; a private aligned copy when libzmq's frame is not 8-aligned.
detail::FieldChunk as_doubles(const Payload& p, std::uint64_t offset) {
  const std::size_t n = p.size() / sizeof(double);
  if (reinterpret_cast<std::uintptr_t>(p.bytes.data()) % alignof(double) == 0)
    return {offset, std::span<const double>(reinterpret_cast<const double*>(p.bytes.data()), n), p.owner};
  auto copy = std::make_shared<std::vector<double>>(n);
  std::memcpy(copy->data(), p.bytes.data(), n * sizeof(double));
  return {offset, std::span<const double>(*copy), copy};
}

}  // namespace

std::uint64_t ChunkSequence::accept(const Header& h) {
  auto name = [this] { return name_(); };
  if (complete_) bad_array(fmt::format("{}: chunk {} after the last chunk", name(), h.chunk_index));
  if (h.total != total_)
    bad_array(fmt::format("{}: wrong array length: {} values announced, the schema expects {}", name(), h.total, total_));
  if (next_index_ == 0) {
    if (h.chunk_count == 0 || h.chunk_count > std::max<std::uint64_t>(total_, 1))
      bad_array(fmt::format("{}: chunk count {} for {} values", name(), h.chunk_count, total_));
    count_ = h.chunk_count;
  } else if (h.chunk_count != count_) {
    bad_array(fmt::format("{}: chunk count changed from {} to {}", name(), count_, h.chunk_count));
  }
  if (h.chunk_index != next_index_)
    bad_array(fmt::format("{}: chunk {} where chunk {} was due (chunks come in order)", name(), h.chunk_index, next_index_));
  if (h.offset != next_offset_)
    bad_array(fmt::format("{}: chunk {} starts at value {}, expected {}", name(), h.chunk_index, h.offset, next_offset_));
  if (h.payload_bytes % element_bytes_ != 0)
    bad_array(fmt::format("{}: chunk of {} bytes is not a whole number of {}-byte values", name(), h.payload_bytes,
                          element_bytes_));
  const std::uint64_t n = h.payload_bytes / element_bytes_;
  if (n == 0 && total_ != 0) bad_array(fmt::format("{}: empty chunk {}", name(), h.chunk_index));
  if (n > total_ - next_offset_)
    bad_array(fmt::format("{}: chunk {} ends at value {}, beyond the array's {} values", name(), h.chunk_index,
                          next_offset_ + n, total_));
  next_offset_ += n;
  ++next_index_;
  const bool last = next_index_ == count_;
  if (last && next_offset_ != total_)
    bad_array(fmt::format("{}: wrong array length: the last chunk ends at value {} of {}", name(), next_offset_, total_));
  if (!last && next_offset_ == total_)
    bad_array(fmt::format("{}: all {} values arrived after chunk {} of {}", name(), total_, next_index_, count_));
  complete_ = last;
  return n;
}

Inbound::Inbound(Config config)
    : config_(std::move(config)),
      cells_(config_.cells),
      expected_sequence_(config_.first_sequence),
      cells_done_(config_.local == Role::fluid) {
  for (const auto& f : incoming_fields()) incoming_ranges_.push_back(value_range(f.name));
}

const std::vector<FieldSpec>& Inbound::incoming_fields() const {
  return config_.local == Role::controller ? config_.schema.fluid_writes : config_.schema.controller_writes;
}

void Inbound::unexpected(const Header& h, std::string_view why) const {
  throw BridgeError(ErrorCode::unexpected_message, "", fmt::format("unexpected {}: {}", to_string(h.type), why));
}

void Inbound::start_fields() {
  field_ = 0;
  field_chunks_.reset();
  chunks_.clear();
  fields_.clear();
  fields_done_ = incoming_fields().empty();
}

void Inbound::sent_window(const Window& w) {
  window_ = w;
  if (config_.local == Role::controller) start_fields();
}

std::optional<InboundEvent> Inbound::accept(const Header& h, const Payload& payload) {
  if (h.type == MessageType::status) {
    if (h.sequence + 1 != expected_sequence_)
      throw BridgeError(ErrorCode::malformed_message, "",
                        fmt::format("STATUS after message {} but {} messages arrived (lost or duplicated message)",
                                    h.sequence, expected_sequence_ - 1));
    return PeerStatus{decode_status(payload.bytes)};
  }
  if (h.sequence != expected_sequence_)
    throw BridgeError(ErrorCode::malformed_message, "",
                      fmt::format("{} with sequence number {}, expected {} (lost, duplicated or reordered message)",
                                  to_string(h.type), h.sequence, expected_sequence_));
  ++expected_sequence_;
  switch (h.type) {
    case MessageType::abort: return PeerAbort{decode_abort(payload.bytes)};
    case MessageType::cells:
      if (config_.local != Role::controller) unexpected(h, "only the fluid sends its cells");
      return accept_cells(h, payload);
    case MessageType::window:
      if (config_.local != Role::fluid) unexpected(h, "only the controller opens windows");
      return accept_window(h);
    case MessageType::field:
      if (!cells_done_) unexpected(h, "the cell layout is not complete yet");
      return accept_field(h, payload);
    case MessageType::goodbye:
      if (config_.local == Role::controller && !sent_goodbye_)
        unexpected(h, fmt::format("the fluid said GOODBYE before the controller ended the run{}",
                                  window_ ? fmt::format(" (in window {})", window_->index) : std::string()));
      if (!fields_done_) unexpected(h, fmt::format("GOODBYE in the middle of the fields of window {}", window_->index));
      return PeerGoodbye{decode_goodbye(payload.bytes)};
    default: unexpected(h, "not allowed after the handshake");
  }
}

std::optional<InboundEvent> Inbound::accept_window(const Header& h) {
  if (!fields_done_)
    unexpected(h, fmt::format("window {} opened before the controller's fields of window {} were complete", h.window,
                              window_->index));
  if (!(h.dT > 0)) unexpected(h, fmt::format("window {} with dT = {} (must be > 0)", h.window, h.dT));
  if (window_ && h.window != window_->index + 1)
    unexpected(h, fmt::format("window {} after window {} (windows advance by one)", h.window, window_->index));
  if (h.iteration != 0) throw BridgeError(ErrorCode::unsupported, "", "window iterations (implicit scheme) are not part of protocol version 1");
  window_ = Window{h.window, h.t, h.dT, h.iteration};
  start_fields();
  return WindowOpened{*window_};
}

std::optional<InboundEvent> Inbound::accept_field(const Header& h, const Payload& payload) {
  if (!window_) unexpected(h, "no window is open");
  if (fields_done_) unexpected(h, fmt::format("all fields of window {} have arrived already", window_->index));
  if (h.window != window_->index || h.t != window_->t || h.dT != window_->dT || h.iteration != window_->iteration)
    bad_array(fmt::format("FIELD for window {} (t = {}, dT = {}) but window {} (t = {}, dT = {}) is open", h.window, h.t,
                          h.dT, window_->index, window_->t, window_->dT));
  const auto& specs = incoming_fields();
  if (h.array != field_)
    bad_array(fmt::format("field id {} where field {} ('{}') was due: fields come in schema order", h.array, field_,
                          specs[field_].name));
  const FieldSpec& spec = specs[field_];
  if (!field_chunks_)
    field_chunks_.emplace([spec = &spec, cells = cells_.cells] {
      return fmt::format("field '{}' ({} cells x {})", spec->name, cells, spec->components);
    }, cells_.cells * spec.components, sizeof(double));
  field_chunks_->accept(h);
  if (!payload.empty()) {
    chunks_.push_back(as_doubles(payload, h.offset));
    check_values({&spec, incoming_ranges_[field_], &cells_, window_->index}, chunks_.back().values, h.offset, "sent");
  }
  if (!field_chunks_->complete()) return std::nullopt;
  fields_.emplace_back(spec, static_cast<std::size_t>(cells_.cells * spec.components), std::move(chunks_));
  chunks_.clear();
  field_chunks_.reset();
  if (++field_ < specs.size()) return std::nullopt;
  fields_done_ = true;
  return FieldsReceived{Fields(*window_, std::move(fields_))};
}

std::optional<InboundEvent> Inbound::accept_cells(const Header& h, const Payload& payload) {
  if (cells_done_) unexpected(h, "the cell layout is complete already");
  const bool block = cells_.kind == CellSummary::Kind::block;
  // Arrays in order: block: solid mask; cloud: centroids, volumes.
  const std::uint32_t expected_array = block ? 0u : 1u + cell_array_;
  if (h.array != expected_array)
    bad_cells(fmt::format("CELLS array {} where array {} was due", h.array, expected_array));
  const std::size_t element = block ? 1 : sizeof(double);
  const std::uint64_t total = (block || h.array == 2) ? cells_.cells : 3 * cells_.cells;
  if (!cell_chunks_) {
    cell_chunks_.emplace([array = h.array, cells = cells_.cells] { return fmt::format("cell array {} ({} cells)", array, cells); },
                         total, element);
    cell_bytes_.clear();
    cell_bytes_.reserve(total * element);  // total was checked against max_cells in HELLO
  }
  cell_chunks_->accept(h);
  const std::size_t at = cell_bytes_.size();
  cell_bytes_.resize(at + payload.size());
  if (!payload.empty()) std::memcpy(cell_bytes_.data() + at, payload.bytes.data(), payload.size());
  if (!cell_chunks_->complete()) return std::nullopt;
  cell_chunks_.reset();
  if (block) {
    block_.origin = {cells_.origin[0], cells_.origin[1], cells_.origin[2]};
    block_.spacing = {cells_.spacing[0], cells_.spacing[1], cells_.spacing[2]};
    block_.counts = {cells_.counts[0], cells_.counts[1], cells_.counts[2]};
    block_.solid.resize(cell_bytes_.size());
    std::memcpy(block_.solid.data(), cell_bytes_.data(), cell_bytes_.size());
  } else {
    auto& dst = h.array == 1 ? cloud_.centroids : cloud_.volumes;
    dst.resize(cell_bytes_.size() / sizeof(double));
    std::memcpy(dst.data(), cell_bytes_.data(), cell_bytes_.size());
    if (h.array == 1) {
      ++cell_array_;
      return std::nullopt;
    }
  }
  cell_bytes_ = {};
  cells_done_ = true;
  CellLayout layout = block ? CellLayout(std::move(block_)) : CellLayout(std::move(cloud_));
  validate_cells(layout, cells_.cells);
  return CellsReceived{std::move(layout)};
}

std::string describe_cell(const CellSummary& cells, std::uint64_t cell) {
  if (cells.kind != CellSummary::Kind::block || cells.counts[0] == 0 || cells.counts[1] == 0)
    return fmt::format("cell {}", cell);
  const auto nx = cells.counts[0], ny = cells.counts[1];
  return fmt::format("cell {} (i = {}, j = {}, k = {})", cell, cell % nx, cell / nx % ny, cell / (nx * ny));
}

void check_values(const ValueCheck& c, std::span<const double> values, std::uint64_t first_element, std::string_view what) {
  const auto bad = first_value_outside(values, c.range);
  if (!bad) return;
  const std::uint64_t element = first_element + *bad;
  const std::uint64_t comps = std::max<std::uint64_t>(c.spec->components, 1);
  const std::uint64_t component = element % comps;
  constexpr std::array<char, 3> xyz{'x', 'y', 'z'};
  const std::string name = comps == 1   ? c.spec->name
                           : comps == 3 ? fmt::format("{}[{}]", c.spec->name, xyz[component])
                                        : fmt::format("{}[{}]", c.spec->name, component);
  throw BridgeError(ErrorCode::bad_value, "",
                    fmt::format("{} {} = {} at {} in window {}, which must be {}", what, name, values[*bad],
                                describe_cell(*c.cells, element / comps), c.window, c.range.describe(c.spec->unit)));
}

CellSummary summarize(const CellLayout& cells) {
  CellSummary s;
  s.cells = cell_count(cells);
  if (const auto* b = std::get_if<CartesianBlock>(&cells)) {
    s.kind = CellSummary::Kind::block;
    for (int d = 0; d < 3; ++d) {
      s.origin[d] = b->origin[static_cast<std::size_t>(d)];
      s.spacing[d] = b->spacing[static_cast<std::size_t>(d)];
      s.counts[d] = b->counts[static_cast<std::size_t>(d)];
    }
  } else {
    s.kind = CellSummary::Kind::cloud;
  }
  return s;
}

void validate_summary(const CellSummary& s, std::uint64_t max_cells) {
  if (s.cells == 0) bad_cells("a layout without cells");
  if (s.cells > max_cells) bad_cells(fmt::format("{} cells, more than the limit of {} (max_cells)", s.cells, max_cells));
  if (s.kind != CellSummary::Kind::block) return;
  std::uint64_t product = 1;
  for (int d = 0; d < 3; ++d) {
    const auto c = s.counts[d];
    if (c == 0) bad_cells(fmt::format("block count {} in direction {}", c, d));
    if (c > max_cells || product > max_cells / c)
      bad_cells(fmt::format("block counts {} x {} x {} exceed the limit of {} cells", s.counts[0], s.counts[1], s.counts[2],
                            max_cells));
    product *= c;
    if (!(std::isfinite(s.spacing[d]) && s.spacing[d] > 0))
      bad_cells(fmt::format("block spacing {} in direction {} (must be finite and > 0)", s.spacing[d], d));
    if (!std::isfinite(s.origin[d])) bad_cells(fmt::format("block origin {} in direction {} is not finite", s.origin[d], d));
  }
  if (product != s.cells)
    bad_cells(fmt::format("block of {} x {} x {} = {} cells announced as {} cells", s.counts[0], s.counts[1], s.counts[2],
                          product, s.cells));
}

void validate_cells(const CellLayout& cells, std::uint64_t max_cells) {
  const CellSummary s = summarize(cells);
  if (const auto* b = std::get_if<CartesianBlock>(&cells)) {
    std::uint64_t product = 1;
    for (auto c : b->counts) product *= c;  // overflow is caught by validate_summary below
    CellSummary checked = s;
    checked.cells = product;
    validate_summary(checked, max_cells);
    if (b->solid.size() != product)
      bad_cells(fmt::format("solid mask of {} bytes for {} cells", b->solid.size(), product));
    for (std::size_t i = 0; i < b->solid.size(); ++i)
      if (b->solid[i] > 1) bad_cells(fmt::format("solid mask value {} at cell {} (0 = fluid, 1 = solid)", b->solid[i], i));
    return;
  }
  const auto& c = std::get<CellCloud>(cells);
  validate_summary(s, max_cells);
  if (c.centroids.size() != 3 * c.volumes.size())
    bad_cells(fmt::format("{} centroid values for {} cells (3 per cell)", c.centroids.size(), c.volumes.size()));
  if (!finite_all(c.centroids)) bad_cells("a cell centroid is not finite");
  for (std::size_t i = 0; i < c.volumes.size(); ++i)
    if (!(std::isfinite(c.volumes[i]) && c.volumes[i] > 0))
      bad_cells(fmt::format("cell {} has volume {} (must be finite and > 0)", i, c.volumes[i]));
}

}  // namespace kiln::bridge::wire
