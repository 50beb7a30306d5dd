#include "kiln/scene/scene_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "scene_document.hpp"

namespace kiln {

namespace {

std::shared_ptr<detail::SceneDocument> make_document(toml::value data, std::string name) {
  auto doc = std::make_shared<detail::SceneDocument>();
  doc->file_name = std::move(name);
  doc->data = std::move(data);
  doc->root.value = &doc->data;
  return doc;
}

// toml11 reports "[error] toml::parse_...: message\n --> file\n   |\n 3 | text\n   | ^-- hint".
// Keep its first line as the reason and its own line number as ours.
SceneError syntax_error(const toml::syntax_error& e, const std::string& name) {
  std::string text = e.what();
  std::string reason = text.substr(0, text.find('\n'));
  const std::string tag = "[error] ";
  if (reason.starts_with(tag)) reason.erase(0, tag.size());
  const auto colon = reason.find(": ");
  if (reason.starts_with("toml::") && colon != std::string::npos) reason.erase(0, colon + 2);
  return SceneError(SourceWhere{name, e.location().line()}, fmt::format("TOML syntax error: {}", reason));
}

void check_node(const detail::TableNode& node, const std::shared_ptr<detail::SceneDocument>& doc,
                const std::vector<std::string>& skip_top) {
  Params(doc, const_cast<detail::TableNode*>(&node)).reject_unread_keys();
  for (const auto& [key, child] : node.children) {
    if (node.path.empty() && std::ranges::find(skip_top, key) != skip_top.end()) continue;
    check_node(*child, doc, skip_top);
  }
  for (const auto& [key, items] : node.arrays)
    for (const auto& item : items) check_node(*item, doc, skip_top);
}

}  // namespace

SceneFile::SceneFile(std::shared_ptr<detail::SceneDocument> doc) : doc_(std::move(doc)) {}

SceneFile SceneFile::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(SourceWhere{file.string(), 0}, "cannot open the scene file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

SceneFile SceneFile::parse(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  try {
    return SceneFile(make_document(toml::parse(in, name), name));
  } catch (const toml::syntax_error& e) {
    throw syntax_error(e, name);
  }
}

Params SceneFile::root() const { return Params(doc_, &doc_->root); }

std::filesystem::path SceneFile::file() const { return doc_->file_name; }

std::filesystem::path SceneFile::directory() const {
  return std::filesystem::absolute(doc_->file_name).parent_path();
}

void SceneFile::check_unread(const std::vector<std::string>& owned_elsewhere) const {
  // Tables owned by the other process count as known at the top level; their insides are theirs.
  for (const auto& t : owned_elsewhere) (void)root().has(t);
  check_node(doc_->root, doc_, owned_elsewhere);
}

const std::vector<std::string>& SceneTables::fluid_only() {
  static const std::vector<std::string> tables{"fluid"};
  return tables;
}

const std::vector<std::string>& SceneTables::particles_only() {
  static const std::vector<std::string> tables{"particles", "material", "drying", "heat_transfer",
                                               "mass_transfer", "integrator", "dem", "prescribed_gas",
                                               "contact", "contact_heat", "drag", "walls", "insertion",
                                               "outlets", "liquid_bridge", "zones",
                                               "particle_output"};
  return tables;
}

}  // namespace kiln
