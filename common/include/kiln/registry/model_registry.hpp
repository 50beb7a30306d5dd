#pragma once
// One table per model family, no macros (see ../shared/STYLE.md, "Model registry").
//
// Each row names the scene value, the paper and equations the model implements, its parameters
// (for --list-models and docs/models.md) and a minimal scene table that builds it (the registry
// test constructs every row from its example). select() reads `model = "..."` from a scene table,
// builds the model, rejects any key the model did not read, and logs the choice.
#include <algorithm>
#include <concepts>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "kiln/scene/params.hpp"

namespace kiln {

/// "unknown <family> '<name>' (did you mean '<closest>'?); valid: a, b, c" (kiln/scene/suggest).
std::string unknown_name_message(std::string_view family, std::string_view name, const std::vector<std::string>& valid);

template <class Model>
struct ModelEntry {
  std::string_view name;        // scene-file value, snake_case
  std::string_view reference;   // paper and equation numbers
  std::string_view parameters;  // "key [unit] (default): meaning; ..." or "" when none
  std::string_view example;     // TOML body of a table that builds this model
  std::unique_ptr<Model> (*create)(const Params&);
};

template <class Impl, class Model>
std::unique_ptr<Model> make(const Params& p) {
  return std::make_unique<Impl>(p);
}

/// A row of any registry table: ModelEntry, or a row that carries a function or a reader instead of
/// `create` (flux limiters, vapour diffusivities, boundary types, distributions). Every family is
/// chosen by name through these same functions, so an unknown name gets the same error everywhere:
/// file:line, "did you mean ...?" and the valid names.
template <class Row>
concept RegistryRow = requires(const Row& r) {
  { r.name } -> std::convertible_to<std::string_view>;
  { r.reference } -> std::convertible_to<std::string_view>;
};

template <RegistryRow Row>
std::vector<std::string> names_of(std::span<const Row> table) {
  std::vector<std::string> names;
  for (const auto& e : table) names.emplace_back(e.name);
  return names;
}

/// The row named by `p[key]` (a scene error naming the valid names when there is none).
template <RegistryRow Row>
const Row& entry_named(std::span<const Row> table, std::string_view family, const Params& p,
                       std::string_view key = "model") {
  const std::string name = p.choice(key, names_of(table));
  const auto it = std::ranges::find(table, std::string_view{name}, &Row::name);
  (void)family;
  return *it;
}

/// The row called `name`, for names that do not come from a scene (defaults, settings already
/// checked): std::invalid_argument with the suggestion and the valid names when there is none.
template <RegistryRow Row>
const Row& entry_named(std::span<const Row> table, std::string_view family, std::string_view name) {
  const auto it = std::ranges::find(table, name, &Row::name);
  if (it != table.end()) return *it;
  throw std::invalid_argument(unknown_name_message(family, name, names_of(table)));
}

/// The same with a default when `p` has no `key`.
template <RegistryRow Row>
const Row& entry_named_or(std::span<const Row> table, std::string_view family, const Params& p, std::string_view key,
                          std::string_view fallback) {
  if (p.has(key)) return entry_named(table, family, p, key);
  return entry_named(table, family, fallback);
}

/// Builds the model named by `p[key]` from `table`; the table `p` must hold nothing else.
template <class Model>
std::unique_ptr<Model> select(std::span<const ModelEntry<Model>> table, std::string_view family, const Params& p,
                              std::string_view key = "model") {
  const auto& entry = entry_named(table, family, p, key);
  auto model = entry.create(p);
  p.reject_unread_keys();  // a misspelt coefficient is an error, not a default
  spdlog::info("{}: {} ({})", family, entry.name, entry.reference);
  return model;
}

/// Markdown section describing a family, used by --list-models and docs/models.md. Rows without
/// parameters or an example (a bare function) show `key = "name"` as their example.
template <RegistryRow Row>
std::string describe_family(std::span<const Row> table, std::string_view family, std::string_view table_name,
                            std::string_view key = "model") {
  std::string out = fmt::format("## {} (`[{}] {} = ...`)\n\n", family, table_name, key);
  for (const auto& e : table) {
    out += fmt::format("### `{}`\n\n{}\n\n", e.name, e.reference);
    if constexpr (requires { e.parameters; })
      if (!e.parameters.empty()) out += fmt::format("Parameters: {}\n\n", e.parameters);
    if constexpr (requires { e.example; })
      out += fmt::format("```toml\n[{}]\n{}\n```\n\n", table_name, e.example);
    else
      out += fmt::format("```toml\n[{}]\n{} = \"{}\"\n```\n\n", table_name, key, e.name);
  }
  return out;
}

}  // namespace kiln
