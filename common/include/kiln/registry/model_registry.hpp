#pragma once
// One table per model family, no macros (see ../shared/STYLE.md, "Model registry").
//
// Each row names the scene value, the paper and equations the model implements, its parameters
// (for --list-models and docs/models.md) and a minimal scene table that builds it (the registry
// test constructs every row from its example). select() reads `model = "..."` from a scene table,
// builds the model, rejects any key the model did not read, and logs the choice.
#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "kiln/scene/params.hpp"

namespace kiln {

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

template <class Model>
std::vector<std::string> names_of(std::span<const ModelEntry<Model>> table) {
  std::vector<std::string> names;
  for (const auto& e : table) names.emplace_back(e.name);
  return names;
}

template <class Model>
const ModelEntry<Model>& entry_named(std::span<const ModelEntry<Model>> table, std::string_view family,
                                     const Params& p, std::string_view key = "model") {
  const std::string name = p.choice(key, names_of(table));
  const auto it = std::ranges::find(table, std::string_view{name}, &ModelEntry<Model>::name);
  (void)family;
  return *it;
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

/// Markdown section describing a family, used by --list-models and docs/models.md.
template <class Model>
std::string describe_family(std::span<const ModelEntry<Model>> table, std::string_view family,
                            std::string_view table_name) {
  std::string out = fmt::format("## {} (`[{}] model = ...`)\n\n", family, table_name);
  for (const auto& e : table) {
    out += fmt::format("### `{}`\n\n{}\n\n", e.name, e.reference);
    if (!e.parameters.empty()) out += fmt::format("Parameters: {}\n\n", e.parameters);
    out += fmt::format("```toml\n[{}]\n{}\n```\n\n", table_name, e.example);
  }
  return out;
}

}  // namespace kiln
