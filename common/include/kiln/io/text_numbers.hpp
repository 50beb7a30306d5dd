#pragma once
// Numbers in text data files (STL, positions files): a whole token as a double, or nothing.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kiln {

/// The token as a number ("0.5", "-1e3", also "nan" and "inf", which the caller refuses by name),
/// or nullopt when any part of it is not a number.
std::optional<double> parse_number(std::string_view token);

/// The whitespace-separated tokens of a line.
std::vector<std::string> split_words(std::string_view line);

}  // namespace kiln
