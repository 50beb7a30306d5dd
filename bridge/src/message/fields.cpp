#include "kiln/bridge/fields.hpp"

#include "kiln/bridge/settings.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kiln::bridge {

namespace {

// The names in catalogue order, for the message that refuses any other.
const std::vector<std::string_view>& names() {
  static const std::vector<std::string_view> all = [] {
    std::vector<std::string_view> n;
    for (const auto& e : catalogue()) n.push_back(e.name);
    return n;
  }();
  return all;
}

}  // namespace

std::optional<FieldId> find_field(std::string_view name) noexcept {
  const auto it = std::ranges::find(catalogue(), name, &CatalogueEntry::name);
  if (it == catalogue().end()) return std::nullopt;
  return it->id;
}

FieldSpec catalogue_field(FieldId f) {
  const auto& e = catalogue_entry(f);
  return FieldSpec{std::string(e.name), Location::cell, e.components, std::string(e.unit)};
}

FieldSpec catalogue_field(std::string_view name) {
  const auto f = find_field(name);
  if (!f)
    throw std::invalid_argument(fmt::format("'{}' is not a catalogue field; valid: {}", name, fmt::join(names(), ", ")));
  return catalogue_field(*f);
}

std::vector<FieldSpec> catalogue_fields(std::initializer_list<std::string_view> names) {
  std::vector<FieldSpec> out;
  for (auto n : names) out.push_back(catalogue_field(n));
  return out;
}

std::vector<FieldRead> catalogue_reads(std::initializer_list<std::string_view> names, Need need) {
  std::vector<FieldRead> out;
  for (auto n : names) out.push_back({catalogue_field(n), need});
  return out;
}

std::string ValueRange::describe(std::string_view unit) const {
  const std::string u = unit.empty() || unit == "1" ? "" : fmt::format(" {}", unit);
  const bool low = std::isfinite(lowest), high = std::isfinite(highest);
  if (low && high)
    return fmt::format("finite and in {}{:g}, {:g}{}{}", lowest_open ? '(' : '[', lowest, highest, highest_open ? ')' : ']', u);
  if (low) return fmt::format("finite and {} {:g}{}", lowest_open ? ">" : ">=", lowest, u);
  if (high) return fmt::format("finite and {} {:g}{}", highest_open ? "<" : "<=", highest, u);
  return "finite";
}

ValueRange value_range(std::string_view name) noexcept {
  const auto f = find_field(name);
  return f ? catalogue_entry(*f).range : ValueRange{};
}

FieldUse& FieldUse::operator+=(const FieldUse& other) {
  for (const auto f : other.writes)
    if (std::ranges::find(writes, f) == writes.end()) writes.push_back(f);
  for (const auto& r : other.reads) {
    const auto it = std::ranges::find(reads, r.id, &Read::id);
    if (it == reads.end())
      reads.push_back(r);
    else if (r.need == Need::required)
      it->need = Need::required;
  }
  return *this;
}

FieldOffer field_offer(const FieldUse& use) {
  FieldOffer offer;
  for (const auto f : use.writes) offer.writes.push_back(catalogue_field(f));
  for (const auto& r : use.reads) offer.reads.push_back({catalogue_field(r.id), r.need});
  return offer;
}

std::optional<std::size_t> first_value_outside(std::span<const double> values, const ValueRange& range) noexcept {
  // One branch-free pass in the common case (everything fine); the index only when something is not.
  bool all = true;
  for (const double v : values) all &= range.contains(v);
  if (all) return std::nullopt;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!range.contains(values[i])) return i;
  return std::nullopt;
}

std::string describe(const FieldSpec& f) {
  return fmt::format("{} [{} x {}, {}]", f.name, f.components, f.unit.empty() ? "-" : f.unit,
                     f.location == Location::cell ? "cell" : "particle");
}

}  // namespace kiln::bridge
