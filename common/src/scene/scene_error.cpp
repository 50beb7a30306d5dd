#include "kiln/scene/scene_error.hpp"

#include <fmt/format.h>

namespace kiln {

std::string SourceWhere::str() const {
  if (line == 0) return file;
  return fmt::format("{}:{}", file, line);
}

SceneError::SceneError(SourceWhere where, const std::string& message)
    : std::runtime_error(fmt::format("{}: {}", where.str(), message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace kiln
