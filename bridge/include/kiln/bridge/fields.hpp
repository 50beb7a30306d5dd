#pragma once
// Field descriptions for schema negotiation and the canonical catalogue (PROTOCOL.md section 5).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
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

/// The canonical fields, in catalogue order (PROTOCOL.md section 5): first those the gas side
/// writes, then those the particle side writes. Code names a field by its id; the name on the wire
/// is catalogue_entry(id).name.
enum class FieldId : std::uint8_t {
  gas_velocity,
  gas_pressure_gradient,
  gas_temperature,
  vapour_mass_fraction,
  gas_density,
  gas_viscosity,
  gas_pressure,
  solid_volume_fraction,
  drag_coefficient,
  drag_momentum_explicit,
  heat_source,
  vapour_source,
  vapour_enthalpy_source,
};
inline constexpr std::size_t field_count = 13;

struct CatalogueEntry {
  FieldId id{};
  std::string_view name{};
  std::uint16_t components{};
  std::string_view unit{};
  Direction direction;
  std::string_view meaning{};
  ValueRange range{};
};

namespace detail {
using D = Direction;
using F = FieldId;
constexpr double inf = std::numeric_limits<double>::infinity();
// Ranges: what no gas in a dryer (and no source from particles) can be. Velocity: 10 km/s is Mach 30
// in air at 300 K. Pressure gradient: 100 bar across 1 mm. Temperature: below 50 K the gases of a
// dryer are liquid or solid, above 10,000 K a plasma. Density: 1000 kg/m3 is a liquid's. Viscosity:
// gases have 1e-5 .. 1e-4 Pa s, 0.01 Pa s is an oil's. Pressure: absolute, above 0 and below 1000 bar.
// Solid fraction: the gas needs a volume, so below 1. Drag coefficient: beta >= 0 (drag slows the gas
// relative to the particles). The other sources may have either sign and need only be finite.
constexpr ValueRange finite{};
constexpr ValueRange symmetric(double bound) { return {-bound, bound}; }
constexpr ValueRange positive_up_to(double bound) { return {0.0, bound, true, false}; }

// The one table (meaning in the words of PROTOCOL.md, UTF-8). The table of PROTOCOL.md section 5 and
// python/kiln_bridge/catalogue.json are printed from it by kiln-bridge-catalogue (tools/), and
// bridge/tests/message/check_catalogue_tables.py fails when a checked-in copy differs.
inline constexpr std::array<CatalogueEntry, field_count> catalogue_table{{
    {F::gas_velocity, "gas_velocity", 3, "m/s", D::fluid_to_particles, "interstitial gas velocity u_g", symmetric(1e4)},
    {F::gas_pressure_gradient, "gas_pressure_gradient", 3, "Pa/m", D::fluid_to_particles, "∇p", symmetric(1e10)},
    {F::gas_temperature, "gas_temperature", 1, "K", D::fluid_to_particles, "T_g", {50.0, 1e4}},
    {F::vapour_mass_fraction, "vapour_mass_fraction", 1, "kg/kg", D::fluid_to_particles, "Y_v", {0.0, 1.0}},
    {F::gas_density, "gas_density", 1, "kg/m3", D::fluid_to_particles, "ρ_g", positive_up_to(1e3)},
    {F::gas_viscosity, "gas_viscosity", 1, "Pa s", D::fluid_to_particles, "μ_g", positive_up_to(1e-2)},
    {F::gas_pressure, "gas_pressure", 1, "Pa", D::fluid_to_particles, "absolute pressure p", positive_up_to(1e8)},
    {F::solid_volume_fraction, "solid_volume_fraction", 1, "1", D::particles_to_fluid,
     "window-averaged solid fraction (gas fraction = 1 − it)", {0.0, 1.0, false, true}},
    {F::drag_coefficient, "drag_coefficient", 1, "kg/(m3 s)", D::particles_to_fluid,
     "implicit drag β: gas momentum source = drag_momentum_explicit − β u_g", {0.0, inf}},
    {F::drag_momentum_explicit, "drag_momentum_explicit", 3, "N/m3", D::particles_to_fluid,
     "explicit part of the drag momentum source", finite},
    {F::heat_source, "heat_source", 1, "W/m3", D::particles_to_fluid, "convective heat into the gas", finite},
    {F::vapour_source, "vapour_source", 1, "kg/(m3 s)", D::particles_to_fluid, "evaporated water into the gas", finite},
    {F::vapour_enthalpy_source, "vapour_enthalpy_source", 1, "W/m3", D::particles_to_fluid,
     "enthalpy carried by the evaporated vapour", finite},
}};

/// The first id of a direction and how many follow it (the table holds each direction in one run).
constexpr std::size_t first_of(Direction d) {
  std::size_t i = 0;
  while (i < field_count && catalogue_table[i].direction != d) ++i;
  return i;
}
constexpr std::size_t count_of(Direction d) {
  std::size_t n = 0;
  for (const auto& e : catalogue_table) n += e.direction == d ? 1 : 0;
  return n;
}
constexpr bool ids_are_positions_and_directions_contiguous() {
  for (std::size_t i = 0; i < field_count; ++i) {
    if (static_cast<std::size_t>(catalogue_table[i].id) != i) return false;
    const auto d = catalogue_table[i].direction;
    if (i < first_of(d) || i >= first_of(d) + count_of(d)) return false;
  }
  return true;
}
static_assert(ids_are_positions_and_directions_contiguous(), "catalogue rows: in FieldId order, each direction in one run");
}  // namespace detail

/// The canonical fields (all located on cells). Foreign codes use exactly these names and units.
[[nodiscard]] constexpr std::span<const CatalogueEntry> catalogue() noexcept { return detail::catalogue_table; }
/// The fields one side writes (fluid_to_particles: the gas fields; particles_to_fluid: the sources).
[[nodiscard]] constexpr std::span<const CatalogueEntry> catalogue(Direction d) noexcept {
  return catalogue().subspan(detail::first_of(d), detail::count_of(d));
}
[[nodiscard]] constexpr const CatalogueEntry& catalogue_entry(FieldId f) noexcept {
  return detail::catalogue_table[static_cast<std::size_t>(f)];
}
[[nodiscard]] constexpr std::string_view name_of(FieldId f) noexcept { return catalogue_entry(f).name; }
/// The id of a catalogue field's name; nullopt for any other name.
[[nodiscard]] std::optional<FieldId> find_field(std::string_view name) noexcept;

/// The catalogue field `name` as a FieldSpec; throws std::invalid_argument listing valid names.
[[nodiscard]] FieldSpec catalogue_field(std::string_view name);
[[nodiscard]] FieldSpec catalogue_field(FieldId f);
/// Several catalogue fields at once, e.g. writes = catalogue_fields({"gas_velocity", "gas_temperature"}).
[[nodiscard]] std::vector<FieldSpec> catalogue_fields(std::initializer_list<std::string_view> names);
/// Reads of catalogue fields with one need.
[[nodiscard]] std::vector<FieldRead> catalogue_reads(std::initializer_list<std::string_view> names,
                                                     Need need = Need::required);

/// One T per field of direction D, indexed by field id: the solvers' mirror structs (gas fields,
/// particle sources) are these, so they hold exactly the catalogue's fields.
template <Direction D, class T>
struct PerField {
  static constexpr Direction direction = D;
  std::array<T, detail::count_of(D)> by_position{};

  [[nodiscard]] static constexpr bool holds(FieldId f) noexcept { return catalogue_entry(f).direction == D; }
  [[nodiscard]] constexpr T& operator[](FieldId f) { return by_position[slot(f)]; }
  [[nodiscard]] constexpr const T& operator[](FieldId f) const { return by_position[slot(f)]; }
  /// The ids of this direction, in catalogue order (for loops: for (auto f : ids()) ...).
  [[nodiscard]] static constexpr std::array<FieldId, detail::count_of(D)> ids() noexcept {
    std::array<FieldId, detail::count_of(D)> out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<FieldId>(detail::first_of(D) + i);
    return out;
  }

 private:
  static constexpr std::size_t slot(FieldId f) {
    if (!holds(f)) throw std::out_of_range("field of the other direction");
    return static_cast<std::size_t>(f) - detail::first_of(D);
  }
};

/// Views of per-cell values (compact cell order, vectors interleaved x, y, z); an empty span is a
/// field that is not there.
template <Direction D>
struct FieldViews : PerField<D, std::span<const double>> {
  /// The field of that canonical name (an empty span for any other name).
  [[nodiscard]] std::span<const double> field(std::string_view name) const {
    const auto f = find_field(name);
    return f && this->holds(*f) ? (*this)[*f] : std::span<const double>{};
  }
};

/// The gas on cells, as the fluid computes it and the particle side receives it.
struct GasViews : FieldViews<Direction::fluid_to_particles> {
  [[nodiscard]] std::span<const double> gas_velocity() const { return (*this)[FieldId::gas_velocity]; }
  [[nodiscard]] std::span<const double> gas_pressure_gradient() const { return (*this)[FieldId::gas_pressure_gradient]; }
  [[nodiscard]] std::span<const double> gas_temperature() const { return (*this)[FieldId::gas_temperature]; }
  [[nodiscard]] std::span<const double> vapour_mass_fraction() const { return (*this)[FieldId::vapour_mass_fraction]; }
  [[nodiscard]] std::span<const double> gas_density() const { return (*this)[FieldId::gas_density]; }
  [[nodiscard]] std::span<const double> gas_viscosity() const { return (*this)[FieldId::gas_viscosity]; }
  [[nodiscard]] std::span<const double> gas_pressure() const { return (*this)[FieldId::gas_pressure]; }
};

/// The sources the particles put into the gas, as the particle side sends them and the fluid takes them.
using SourceViews = FieldViews<Direction::particles_to_fluid>;

/// The fields a model reads from the other side and writes for it, in the order it names them.
/// Models declare one; a run adds up those of the models it built and offers the sum.
struct FieldUse {
  struct Read {
    FieldId id;
    Need need = Need::required;
    friend bool operator==(const Read&, const Read&) = default;
  };
  std::vector<FieldId> writes{};
  std::vector<Read> reads{};

  /// Appends the fields `other` uses that this one does not yet; a read that either requires is required.
  FieldUse& operator+=(const FieldUse& other);
  friend bool operator==(const FieldUse&, const FieldUse&) = default;
};

/// The range of a field's values: the catalogue's for a catalogue field, finite for any other.
[[nodiscard]] ValueRange value_range(std::string_view name) noexcept;
/// The index of the first value outside `range` (NaN and infinities included), if any.
[[nodiscard]] std::optional<std::size_t> first_value_outside(std::span<const double> values,
                                                             const ValueRange& range) noexcept;

/// "gas_velocity [3 x m/s, cell]" for messages.
[[nodiscard]] std::string describe(const FieldSpec& f);

}  // namespace kiln::bridge
