#pragma once
// Field descriptions for schema negotiation and the canonical catalogue (PROTOCOL.md section 5).
#include <cstdint>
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

struct CatalogueEntry {
  std::string_view name{};
  std::uint16_t components{};
  std::string_view unit{};
  Direction direction;
  std::string_view meaning{};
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

/// "gas_velocity [3 x m/s, cell]" for messages.
[[nodiscard]] std::string describe(const FieldSpec& f);

}  // namespace kiln::bridge
