#pragma once
// "Did you mean ...?" for misspelt keys and model names.
#include <string>
#include <string_view>
#include <vector>

namespace kiln::detail {

/// Levenshtein distance between two short strings.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace kiln::detail
