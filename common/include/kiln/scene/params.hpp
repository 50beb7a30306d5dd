#pragma once
// A checked view of one table of a scene file.
//
// Every read names its key once; a key that is read is "known", and a scene key that no component
// ever asked for is reported as unknown (with the closest known spelling) by SceneFile::check_unread.
// Numbers are checked against a Range and ints are accepted where floats are expected.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kiln/scene/range.hpp"
#include "kiln/scene/scene_error.hpp"

namespace kiln {

namespace detail {
struct SceneDocument;
struct TableNode;
}  // namespace detail

class Params {
 public:
  Params(std::shared_ptr<detail::SceneDocument> doc, detail::TableNode* node);

  /// Dotted path of this table, e.g. "drying" or "gas.schedule[2]".
  [[nodiscard]] const std::string& path() const;
  [[nodiscard]] std::string where() const;                      // "file:line" of the table
  [[nodiscard]] std::string where(std::string_view key) const;  // "file:line" of a key (or of the table)
  [[nodiscard]] SourceWhere location(std::string_view key) const;

  /// True when the key is present; also declares the key as known.
  [[nodiscard]] bool has(std::string_view key) const;
  /// Declares keys that another reader of this table uses (the executable, the other process) as
  /// known here without reading them, so that SceneFile::check_unread leaves them to that reader.
  void read_elsewhere(std::initializer_list<std::string_view> keys) const;
  /// True when the key is present and holds a table.
  [[nodiscard]] bool is_table(std::string_view key) const;

  [[nodiscard]] double number(std::string_view key, Range range = Range::any()) const;
  [[nodiscard]] double number_or(std::string_view key, double fallback, Range range = Range::any()) const;
  [[nodiscard]] std::int64_t integer(std::string_view key, Range range = Range::any()) const;
  [[nodiscard]] std::int64_t integer_or(std::string_view key, std::int64_t fallback,
                                        Range range = Range::any()) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback) const;
  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::string string_or(std::string_view key, std::string_view fallback) const;
  /// A string that must be one of `allowed`; the error lists them.
  [[nodiscard]] std::string choice(std::string_view key, const std::vector<std::string>& allowed) const;
  [[nodiscard]] std::string choice_or(std::string_view key, std::string_view fallback,
                                      const std::vector<std::string>& allowed) const;
  /// An array of numbers (length checked when expected_size > 0).
  [[nodiscard]] std::vector<double> numbers(std::string_view key, Range range = Range::any(),
                                            std::size_t expected_size = 0) const;
  [[nodiscard]] std::vector<double> numbers_or(std::string_view key, std::vector<double> fallback,
                                               Range range = Range::any(), std::size_t expected_size = 0) const;

  /// A required sub-table; an optional one; an array of tables ([[name]] blocks).
  [[nodiscard]] Params table(std::string_view key) const;
  [[nodiscard]] std::optional<Params> optional_table(std::string_view key) const;
  [[nodiscard]] std::vector<Params> tables(std::string_view key) const;

  /// Names of the keys present in this table (sorted), for tables whose keys are data (e.g. zones).
  [[nodiscard]] std::vector<std::string> keys() const;

  /// Throws SceneError at the key (or the table) with "[path] key: message".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;

  /// Throws for the first key of this table (not sub-tables) that nobody asked for.
  void reject_unread_keys() const;

 private:
  const void* value_of(std::string_view key) const;  // toml::value* or nullptr
  [[noreturn]] void wrong_type(std::string_view key, std::string_view expected) const;
  void declare(std::string_view key) const;
  [[nodiscard]] std::string misspelling_hint(std::string_view key) const;

  std::shared_ptr<detail::SceneDocument> doc_;
  detail::TableNode* node_;
};

}  // namespace kiln
