#pragma once
// Errors that point at the scene file: every message names file, line, key and what was expected.
#include <stdexcept>
#include <string>

namespace kiln {

/// A place in a scene file, printed as "file:line".
struct SourceWhere {
  std::string file;
  unsigned line = 0;  // 0 when the place is the file as a whole
  [[nodiscard]] std::string str() const;
};

/// A scene file that cannot be run as written. what() is "file:line: message".
class SceneError : public std::runtime_error {
 public:
  SceneError(SourceWhere where, const std::string& message);
  [[nodiscard]] const SourceWhere& where() const noexcept { return where_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  SourceWhere where_;
  std::string message_;
};

}  // namespace kiln
