#pragma once
// What a side accepts from its peer after the handshake (PROTOCOL.md section 7): the state machine,
// sequence numbers, and the chunk-by-chunk check of every array against the schema. Everything is
// checked before a byte is copied. Violations throw BridgeError; complete units come out as events.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "kiln/bridge/cells.hpp"
#include "kiln/bridge/data.hpp"
#include "kiln/bridge/settings.hpp"
#include "message/bodies.hpp"
#include "message/header.hpp"
#include "message/payload.hpp"

namespace kiln::bridge::wire {

struct CellsReceived {
  CellLayout cells;
};
struct WindowOpened {
  Window window;
};
struct FieldsReceived {
  Fields fields;
};
struct PeerStatus {
  Status status;
};
struct PeerAbort {
  Abort abort;
};
struct PeerGoodbye {
  Goodbye goodbye;
};
using InboundEvent = std::variant<CellsReceived, WindowOpened, FieldsReceived, PeerStatus, PeerAbort, PeerGoodbye>;

/// Checks one array arriving in chunks (PROTOCOL.md section 3.2).
class ChunkSequence {
 public:
  /// `name` names the array in error messages; it is called only when a chunk is refused.
  ChunkSequence(std::function<std::string()> name, std::uint64_t total, std::size_t element_bytes)
      : name_(std::move(name)), total_(total), element_bytes_(element_bytes) {}
  /// Validates the chunk's header; returns the number of elements it carries.
  std::uint64_t accept(const Header& h);
  [[nodiscard]] bool complete() const noexcept { return complete_; }

 private:
  std::function<std::string()> name_;
  std::uint64_t total_;
  std::size_t element_bytes_;
  std::uint64_t next_offset_ = 0;
  std::uint32_t next_index_ = 0;
  std::uint32_t count_ = 0;
  bool complete_ = false;
};

class Inbound {
 public:
  struct Config {
    Role local = Role::controller;  // the side that receives
    Schema schema;
    CellSummary cells;              // as announced in HELLO
    std::uint64_t first_sequence = 2;  // the peer's next sequence number after its handshake message
  };
  explicit Inbound(Config config);

  /// Feeds one validated-header message from the peer; returns an event when a unit is complete.
  std::optional<InboundEvent> accept(const Header& h, const Payload& payload);

  /// The receiving side sent WINDOW / GOODBYE (the I/O thread calls these as it sends).
  void sent_window(const Window& w);
  void sent_goodbye() noexcept { sent_goodbye_ = true; }

  [[nodiscard]] std::uint64_t cell_count() const noexcept { return cells_.cells; }

 private:
  std::optional<InboundEvent> accept_cells(const Header& h, const Payload& payload);
  std::optional<InboundEvent> accept_field(const Header& h, const Payload& payload);
  std::optional<InboundEvent> accept_window(const Header& h);
  void start_fields();
  [[nodiscard]] const std::vector<FieldSpec>& incoming_fields() const;
  std::vector<ValueRange> incoming_ranges_;  // of incoming_fields(), in the same order
  [[noreturn]] void unexpected(const Header& h, std::string_view why) const;

  Config config_;
  CellSummary cells_;
  std::uint64_t expected_sequence_;
  // cells (controller side)
  bool cells_done_;
  std::uint32_t cell_array_ = 0;
  std::optional<ChunkSequence> cell_chunks_;
  std::vector<std::byte> cell_bytes_;
  CartesianBlock block_;
  CellCloud cloud_;
  // windows and fields
  std::optional<Window> window_;
  bool fields_done_ = true;
  std::uint32_t field_ = 0;
  std::optional<ChunkSequence> field_chunks_;
  std::vector<detail::FieldChunk> chunks_;
  std::vector<Field> fields_;
  bool sent_goodbye_ = false;
};

/// "cell 17 (i = 1, j = 1, k = 0)" in a block, "cell 17" in a cloud.
[[nodiscard]] std::string describe_cell(const CellSummary& cells, std::uint64_t cell);

/// Where a field's values sit in the whole array (for messages), and what they are.
struct ValueCheck {
  const FieldSpec* spec;
  ValueRange range;
  const CellSummary* cells;
  std::uint64_t window;
};
/// Throws BridgeError{bad_value} when one of `values`, elements `first_element` on of the field,
/// is not finite or outside the field's range, naming field, component, cell, value and window:
/// "{what} gas_temperature = nan at cell 17 (i = 1, j = 1, k = 0) in window 3, which must be finite
/// and in [50, 10000] K". `what` is "sent" for the peer's values, "<code> computed" for this side's.
void check_values(const ValueCheck& c, std::span<const double> values, std::uint64_t first_element,
                  std::string_view what);

/// Checks a cell layout: counts, spacing, finite coordinates, positive volumes, mask of 0 and 1.
/// Throws BridgeError{bad_cells}.
void validate_cells(const CellLayout& cells, std::uint64_t max_cells);
/// The HELLO summary of a layout.
[[nodiscard]] CellSummary summarize(const CellLayout& cells);
/// Validates a summary (counts product, limits) before anything is allocated for it.
void validate_summary(const CellSummary& s, std::uint64_t max_cells);

}  // namespace kiln::bridge::wire
