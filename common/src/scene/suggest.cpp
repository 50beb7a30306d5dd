#include "suggest.hpp"

#include <algorithm>
#include <numeric>

#include "kiln/registry/model_registry.hpp"

namespace kiln::detail {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  // A word that starts a candidate ("receding" for "receding_core") is the likeliest meaning.
  if (word.size() >= 3)
    for (const auto& c : candidates)
      if (c.starts_with(word) && c != word) return c;
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace kiln::detail

namespace kiln {

std::string unknown_name_message(std::string_view family, std::string_view name, const std::vector<std::string>& valid) {
  const std::string hint = detail::closest(name, valid);
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  return "unknown " + std::string(family) + " '" + std::string(name) + "'" +
         (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; valid: " + list;
}

}  // namespace kiln
