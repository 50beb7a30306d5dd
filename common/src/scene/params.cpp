#include "kiln/scene/params.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scene_document.hpp"
#include "suggest.hpp"

namespace kiln {

namespace {

const toml::value& as_value(const void* p) { return *static_cast<const toml::value*>(p); }

std::string type_name(const toml::value& v) {
  switch (v.type()) {
    case toml::value_t::boolean: return "a boolean";
    case toml::value_t::integer: return "an integer";
    case toml::value_t::floating: return "a float";
    case toml::value_t::string: return "a string";
    case toml::value_t::array: return "an array";
    case toml::value_t::table: return "a table";
    default: return "a date or time";
  }
}

std::string display(const toml::value& v) {
  if (v.is_string()) return fmt::format("'{}'", v.as_string().str);
  if (v.is_floating()) return fmt::format("{:g}", v.as_floating());
  if (v.is_integer()) return fmt::format("{}", v.as_integer());
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  return type_name(v);
}

}  // namespace

Params::Params(std::shared_ptr<detail::SceneDocument> doc, detail::TableNode* node)
    : doc_(std::move(doc)), node_(node) {}

const std::string& Params::path() const { return node_->path; }

SourceWhere Params::location(std::string_view key) const {
  const void* v = key.empty() ? nullptr : value_of(key);
  const toml::value& at = v ? as_value(v) : *node_->value;
  const auto loc = at.location();
  const unsigned line = loc.line() > 0 && loc.file_name() != "unknown file" ? loc.line() : 0;
  return SourceWhere{doc_->file_name, line};
}

std::string Params::where() const { return location("").str(); }
std::string Params::where(std::string_view key) const { return location(key).str(); }

void Params::declare(std::string_view key) const { node_->known.emplace(key); }

const void* Params::value_of(std::string_view key) const {
  const auto& table = node_->value->as_table();
  const auto it = table.find(std::string(key));
  return it == table.end() ? nullptr : &it->second;
}

void Params::read_elsewhere(std::initializer_list<std::string_view> keys) const {
  for (const auto key : keys) declare(key);
}

bool Params::has(std::string_view key) const {
  declare(key);
  return value_of(key) != nullptr;
}

std::string Params::misspelling_hint(std::string_view key) const {
  std::vector<std::string> unknown;
  for (const auto& k : keys())
    if (!node_->known.contains(k)) unknown.push_back(k);
  const std::string near = detail::closest(key, unknown);
  if (near.empty()) return "";
  return fmt::format(" (is '{}' at {} a misspelling of it?)", near, where(near));
}

void Params::fail(std::string_view key, const std::string& message) const {
  const std::string prefix = node_->path.empty() ? std::string(key) : fmt::format("[{}] {}", node_->path, key);
  throw SceneError(location(key), fmt::format("{}: {}", prefix, message));
}

void Params::fail(const std::string& message) const {
  const std::string prefix = node_->path.empty() ? std::string("scene") : fmt::format("[{}]", node_->path);
  throw SceneError(location(""), fmt::format("{}: {}", prefix, message));
}

void Params::wrong_type(std::string_view key, std::string_view expected) const {
  fail(key, fmt::format("expected {}, got {} ({})", expected, type_name(as_value(value_of(key))),
                        display(as_value(value_of(key)))));
}

bool Params::is_table(std::string_view key) const {
  return has(key) && as_value(value_of(key)).is_table();
}

double Params::number(std::string_view key, Range range) const {
  if (!has(key)) fail(key, fmt::format("missing; expected {}{}", range.describe(), misspelling_hint(key)));
  const toml::value& v = as_value(value_of(key));
  double x = 0;
  if (v.is_floating()) {
    x = v.as_floating();
  } else if (v.is_integer()) {
    x = static_cast<double>(v.as_integer());
  } else {
    wrong_type(key, range.describe());
  }
  if (!range.contains(x)) fail(key, range.refusal(x));
  return x;
}

double Params::number_or(std::string_view key, double fallback, Range range) const {
  return has(key) ? number(key, range) : fallback;
}

std::int64_t Params::integer(std::string_view key, Range range) const {
  std::string expected = range.describe();  // "a number in [1, 5]" -> "an integer in [1, 5]"
  if (expected.starts_with("a number")) expected.replace(0, 8, "an integer");
  if (expected == "a finite number") expected = "an integer";
  if (!has(key)) fail(key, fmt::format("missing; expected {}{}", expected, misspelling_hint(key)));
  const toml::value& v = as_value(value_of(key));
  if (!v.is_integer()) wrong_type(key, expected);
  const std::int64_t n = v.as_integer();
  if (!range.contains(static_cast<double>(n))) fail(key, fmt::format("value {} is out of range; expected {}", n, expected));
  return n;
}

std::int64_t Params::integer_or(std::string_view key, std::int64_t fallback, Range range) const {
  return has(key) ? integer(key, range) : fallback;
}

bool Params::boolean(std::string_view key) const {
  if (!has(key)) fail(key, "missing; expected true or false");
  const toml::value& v = as_value(value_of(key));
  if (!v.is_boolean()) wrong_type(key, "true or false");
  return v.as_boolean();
}

bool Params::boolean_or(std::string_view key, bool fallback) const { return has(key) ? boolean(key) : fallback; }

std::string Params::string(std::string_view key) const {
  if (!has(key)) fail(key, "missing; expected a string" + misspelling_hint(key));
  const toml::value& v = as_value(value_of(key));
  if (!v.is_string()) wrong_type(key, "a string");
  return v.as_string().str;
}

std::string Params::string_or(std::string_view key, std::string_view fallback) const {
  return has(key) ? string(key) : std::string(fallback);
}

std::string Params::choice(std::string_view key, const std::vector<std::string>& allowed) const {
  if (!has(key)) fail(key, fmt::format("missing; expected one of: {}{}", fmt::join(allowed, ", "), misspelling_hint(key)));
  const std::string s = string(key);
  if (std::ranges::find(allowed, s) == allowed.end()) {
    const std::string hint = detail::closest(s, allowed);
    fail(key, fmt::format("unknown value '{}'{}; expected one of: {}", s,
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint), fmt::join(allowed, ", ")));
  }
  return s;
}

std::string Params::choice_or(std::string_view key, std::string_view fallback,
                              const std::vector<std::string>& allowed) const {
  return has(key) ? choice(key, allowed) : std::string(fallback);
}

std::vector<double> Params::numbers(std::string_view key, Range range, std::size_t expected_size) const {
  if (!has(key)) fail(key, "missing; expected an array of numbers");
  const toml::value& v = as_value(value_of(key));
  if (!v.is_array()) wrong_type(key, "an array of numbers");
  std::vector<double> out;
  for (const auto& item : v.as_array()) {
    if (item.is_floating()) {
      out.push_back(item.as_floating());
    } else if (item.is_integer()) {
      out.push_back(static_cast<double>(item.as_integer()));
    } else {
      fail(key, fmt::format("array element {} is {}; expected numbers", out.size(), type_name(item)));
    }
    if (!range.contains(out.back())) fail(key, fmt::format("array element {}: {}", out.size() - 1, range.refusal(out.back())));
  }
  if (expected_size > 0 && out.size() != expected_size)
    fail(key, fmt::format("expected an array of {} numbers, got {}", expected_size, out.size()));
  return out;
}

std::vector<double> Params::numbers_or(std::string_view key, std::vector<double> fallback, Range range,
                                       std::size_t expected_size) const {
  return has(key) ? numbers(key, range, expected_size) : fallback;
}

Params Params::table(std::string_view key) const {
  if (!has(key))
    fail(key, fmt::format("missing table [{}{}{}]{}", node_->path, node_->path.empty() ? "" : ".", key, misspelling_hint(key)));
  const toml::value& v = as_value(value_of(key));
  if (!v.is_table()) wrong_type(key, "a table");
  auto& slot = node_->children[std::string(key)];
  if (!slot) {
    slot = std::make_unique<detail::TableNode>();
    slot->value = &v;
    slot->path = node_->path.empty() ? std::string(key) : fmt::format("{}.{}", node_->path, key);
  }
  return Params(doc_, slot.get());
}

std::optional<Params> Params::optional_table(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<Params> Params::tables(std::string_view key) const {
  if (!has(key)) return {};
  const toml::value& v = as_value(value_of(key));
  if (!v.is_array()) wrong_type(key, "an array of tables ([[...]] blocks)");
  auto& slots = node_->arrays[std::string(key)];
  const auto& items = v.as_array();
  if (slots.size() != items.size()) {
    slots.clear();
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!items[i].is_table())
        fail(key, fmt::format("element {} is {}; expected a table", i, type_name(items[i])));
      auto node = std::make_unique<detail::TableNode>();
      node->value = &items[i];
      node->path = fmt::format("{}{}{}[{}]", node_->path, node_->path.empty() ? "" : ".", key, i);
      slots.push_back(std::move(node));
    }
  }
  std::vector<Params> out;
  for (auto& n : slots) out.emplace_back(doc_, n.get());
  return out;
}

std::vector<std::string> Params::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : node_->value->as_table()) out.push_back(k);
  std::ranges::sort(out);
  return out;
}

void Params::reject_unread_keys() const {
  for (const auto& key : keys()) {
    if (node_->known.contains(key)) continue;
    std::vector<std::string> known(node_->known.begin(), node_->known.end());
    const std::string hint = detail::closest(key, known);
    const bool is_table = as_value(value_of(key)).is_table();
    fail(key, fmt::format("unknown {}{}{}", is_table ? "table" : "key",
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                          known.empty() ? "" : fmt::format("; known keys here: {}", fmt::join(known, ", "))));
  }
}

}  // namespace kiln
