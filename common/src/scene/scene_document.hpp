#pragma once
// Internal: the parsed TOML tree plus the record of which keys each component asked for.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <toml.hpp>

namespace kiln::detail {

struct TableNode {
  const toml::value* value = nullptr;  // a TOML table
  std::string path;                    // "" for the root, "drying", "gas.schedule[1]"
  std::set<std::string, std::less<>> known;
  std::map<std::string, std::unique_ptr<TableNode>, std::less<>> children;
  std::map<std::string, std::vector<std::unique_ptr<TableNode>>, std::less<>> arrays;
};

struct SceneDocument {
  std::string file_name;
  toml::value data;
  TableNode root;
};

}  // namespace kiln::detail
