#include "kiln/bridge/data.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kiln::bridge {

namespace {

template <class Names>
[[noreturn]] void no_such_field(std::string_view name, const Names& names, std::string_view where) {
  throw std::out_of_range(fmt::format("no field '{}' in {}; the negotiated fields are: {}", name, where,
                                      names.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(names, ", "))));
}

}  // namespace

Field::Field(FieldSpec spec, std::size_t size, std::vector<detail::FieldChunk> chunks)
    : spec_(std::move(spec)), size_(size), chunks_(std::move(chunks)) {}

std::span<const double> Field::values() const {
  if (chunks_.empty()) return {};
  if (chunks_.size() == 1) return chunks_.front().values;
  if (!joined_) {
    auto joined = std::make_shared<std::vector<double>>(size_);
    copy_to(*joined);
    joined_ = std::move(joined);
  }
  return *joined_;
}

void Field::copy_to(std::span<double> out) const {
  if (out.size() != size_)
    throw std::invalid_argument(fmt::format("copy_to: field '{}' has {} values, destination {}", spec_.name, size_, out.size()));
  for (const auto& c : chunks_) std::memcpy(out.data() + c.offset, c.values.data(), c.values.size_bytes());
}

Fields::Fields(Window window, std::vector<Field> fields) : window_(window), fields_(std::move(fields)) {}

bool Fields::has(std::string_view name) const noexcept {
  return std::ranges::any_of(fields_, [&](const Field& f) { return f.spec().name == name; });
}

const Field& Fields::operator[](std::string_view name) const {
  for (const auto& f : fields_)
    if (f.spec().name == name) return f;
  std::vector<std::string_view> names;
  for (const auto& f : fields_) names.push_back(f.spec().name);
  no_such_field(name, names, fmt::format("the fields received for window {}", window_.index));
}

const std::vector<FieldSpec>& Outbox::fields() const noexcept {
  static const std::vector<FieldSpec> none;
  return specs_ ? *specs_ : none;
}

bool Outbox::has(std::string_view name) const noexcept {
  return std::ranges::any_of(fields(), [&](const FieldSpec& f) { return f.name == name; });
}

std::span<double> Outbox::operator[](std::string_view name) {
  const auto& specs = fields();
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == name) return {buffers_[i].get(), sizes_[i]};
  std::vector<std::string_view> names;
  for (const auto& f : specs) names.push_back(f.name);
  no_such_field(name, names, "this outbox");
}

void Outbox::set(std::string_view name, std::span<const double> values) {
  auto dst = (*this)[name];
  if (dst.size() != values.size())
    throw std::invalid_argument(fmt::format("field '{}' takes {} values ({} cells), got {}", name, dst.size(), items_,
                                            values.size()));
  std::ranges::copy(values, dst.begin());
}

}  // namespace kiln::bridge
