#include "kiln/scene/scene_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <sstream>

#include "scene_document.hpp"
#include "suggest.hpp"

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

// Length of the UTF-8 sequence starting at text[i] (1 for ASCII), or 0 when it is not valid UTF-8
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

// TOML is UTF-8 text: a scene saved as UTF-16, a binary file or stray Latin-1 bytes are refused
// here, naming the place, before the TOML parser reports something less clear.
void require_utf8_text(const std::string& text, const std::string& name) {
  const auto starts = [&](std::string_view bom) { return text.compare(0, bom.size(), bom) == 0; };
  if (starts("\xFF\xFE") || starts("\xFE\xFF") || starts(std::string_view("\0\0\xFE\xFF", 4)))
    throw SceneError(SourceWhere{name, 0}, "the scene file is UTF-16 or UTF-32 text (it starts with a byte-order mark); "
                                           "TOML scenes are UTF-8: save it as UTF-8");
  unsigned line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\0')
      throw SceneError(SourceWhere{name, line}, "the scene file holds a NUL byte: it is not UTF-8 text (a binary file, "
                                                "or UTF-16 without a byte-order mark?)");
    const std::size_t n = utf8_length(text, i);
    if (n == 0)
      throw SceneError(SourceWhere{name, line},
                       fmt::format("the scene file is not UTF-8 text: byte 0x{:02X} does not belong there (a Latin-1 "
                                   "character, or a binary file?); save it as UTF-8",
                                   static_cast<unsigned char>(c)));
    if (c == '\n') ++line;
    i += n;
  }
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
  require_utf8_text(text, name);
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
  // Tables owned by the other process, or by the runner ([study], read by cases/runner/kiln_study.py),
  // count as known at the top level; their insides are theirs.
  std::vector<std::string> skip = owned_elsewhere;
  skip.insert(skip.end(), SceneTables::runner_only().begin(), SceneTables::runner_only().end());
  for (const auto& t : skip) (void)root().has(t);
  check_node(doc_->root, doc_, skip);
}

void SceneFile::check_tables() const {
  const auto& tables = SceneTables::all();
  for (const auto& key : root().keys()) {
    if (std::ranges::find(tables, key) != tables.end()) continue;
    const std::string near = detail::closest(key, tables);
    root().fail(key, fmt::format("unknown table{}; a scene's tables are: {}",
                                 near.empty() ? "" : fmt::format(" (did you mean [{}]?)", near), fmt::join(tables, ", ")));
  }
}

const std::vector<std::string>& SceneTables::all() {
  static const std::vector<std::string> tables = [] {
    std::vector<std::string> t{"run", "coupling"};
    for (const auto* side : {&fluid_only(), &particles_only(), &runner_only()})
      t.insert(t.end(), side->begin(), side->end());
    return t;
  }();
  return tables;
}

const std::vector<std::string>& SceneTables::fluid_only() {
  static const std::vector<std::string> tables{"fluid"};
  return tables;
}

const std::vector<std::string>& SceneTables::runner_only() {
  static const std::vector<std::string> tables{"study"};
  return tables;
}

const std::vector<std::string>& SceneTables::particles_only() {
  static const std::vector<std::string> tables{"particles", "material", "drying", "heat_transfer",
                                               "mass_transfer", "integrator", "dem", "prescribed_gas",
                                               "contact", "contact_heat", "cohesion", "drag", "walls", "insertion",
                                               "outlets", "liquid_bridge", "zones",
                                               "particle_output"};
  return tables;
}

}  // namespace kiln
