#pragma once
// A parsed scene file (TOML). Each process reads the tables it owns and then calls check_unread,
// which rejects misspelt keys and tables (with the closest known spelling) instead of ignoring them.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kiln/scene/params.hpp"

namespace kiln {

class SceneFile {
 public:
  /// Parses the file; throws SceneError with the TOML parser's line on syntax errors.
  static SceneFile load(const std::filesystem::path& file);
  /// Parses scene text held in memory (tests); `name` stands in for the file name in messages.
  static SceneFile parse(const std::string& text, const std::string& name = "scene.toml");

  [[nodiscard]] Params root() const;
  [[nodiscard]] bool has(std::string_view table) const { return root().has(table); }
  [[nodiscard]] Params table(std::string_view name) const { return root().table(name); }
  [[nodiscard]] std::optional<Params> optional_table(std::string_view name) const {
    return root().optional_table(name);
  }
  [[nodiscard]] std::filesystem::path file() const;
  /// The folder of the scene file: relative paths in a scene are relative to it.
  [[nodiscard]] std::filesystem::path directory() const;

  /// Throws SceneError for the first top-level key that is none of the scene's tables
  /// (SceneTables::all), naming the closest one: run before anything is read, so that a misspelt
  /// table is reported as such, not as the absence of the table it was meant to be.
  void check_tables() const;
  /// Throws SceneError for the first key anywhere in the scene that no component asked for.
  /// Top-level tables in `owned_elsewhere` belong to another process and are skipped.
  void check_unread(const std::vector<std::string>& owned_elsewhere = {}) const;

 private:
  explicit SceneFile(std::shared_ptr<detail::SceneDocument> doc);
  std::shared_ptr<detail::SceneDocument> doc_;
};

/// Top-level tables and the process that reads each (used by check_unread on each side).
struct SceneTables {
  static const std::vector<std::string>& fluid_only();      // read only by kiln-fluid
  static const std::vector<std::string>& particles_only();  // read only by kiln-particles
  static const std::vector<std::string>& runner_only();     // read by neither solver: [study] (kiln study)
  static const std::vector<std::string>& all();             // both, and those both read ([run], [coupling])
};

}  // namespace kiln
