#pragma once
// Field descriptions for schema negotiation and the canonical catalogue (PROTOCOL.md section 5).
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace kiln::bridge {

enum class Location : std::uint8_t { cell = 1, particle = 2 };

/// One exchanged array: `components` values per cell (vectors interleaved x,y,z), SI `unit` text.
struct FieldSpec {
  std::string name{};
  Location location = Location::cell;
  std::uint16_t components = 1;
  std::string unit{};
  friend bool operator==(const FieldSpec&, const FieldSpec&) = default;
};

enum class Need : std::uint8_t { optional = 0, required = 1 };

/// A field a side reads: required ones that nobody writes stop the handshake.
struct FieldRead {
  FieldSpec field{};
  Need need = Need::required;
  friend bool operator==(const FieldRead&, const FieldRead&) = default;
};

/// Which side writes a catalogue field.
enum class Direction : std::uint8_t { fluid_to_particles, particles_to_fluid };

/// The values a field may take (every component of every cell): finite, and within [lowest,
/// highest], either end excluded when marked open. An infinite end means "finite" only. Outside it a
/// value is no state of a gas (or of a source) that any dryer reaches: PROTOCOL.md section 5.
struct ValueRange {
  double lowest = -std::numeric_limits<double>::infinity();
  double highest = std::numeric_limits<double>::infinity();
  bool lowest_open = false;
  bool highest_open = false;
  [[nodiscard]] bool contains(double v) const noexcept {
    return std::isfinite(v) && (lowest_open ? v > lowest : v >= lowest) && (highest_open ? v < highest : v <= highest);
  }
  /// "finite and in [50, 10000] K", "finite and >= 0 kg/(m3 s)", "finite".
  [[nodiscard]] std::string describe(std::string_view unit) const;
};

struct CatalogueEntry {
  std::string_view name{};
  std::uint16_t components{};
  std::string_view unit{};
  Direction direction;
  std::string_view meaning{};
  ValueRange range{};
};

/// The canonical fields (all located on cells). Foreign codes use exactly these names and units.
[[nodiscard]] std::span<const CatalogueEntry> catalogue() noexcept;
/// The catalogue field `name` as a FieldSpec; throws std::invalid_argument listing valid names.
[[nodiscard]] FieldSpec catalogue_field(std::string_view name);
/// Several catalogue fields at once, e.g. writes = catalogue_fields({"gas_velocity", "gas_temperature"}).
[[nodiscard]] std::vector<FieldSpec> catalogue_fields(std::initializer_list<std::string_view> names);
/// Reads of catalogue fields with one need.
[[nodiscard]] std::vector<FieldRead> catalogue_reads(std::initializer_list<std::string_view> names,
                                                     Need need = Need::required);

/// The range of a field's values: the catalogue's for a catalogue field, finite for any other.
[[nodiscard]] ValueRange value_range(std::string_view name) noexcept;
/// The index of the first value outside `range` (NaN and infinities included), if any.
[[nodiscard]] std::optional<std::size_t> first_value_outside(std::span<const double> values,
                                                             const ValueRange& range) noexcept;

/// "gas_velocity [3 x m/s, cell]" for messages.
[[nodiscard]] std::string describe(const FieldSpec& f);

}  // namespace kiln::bridge
