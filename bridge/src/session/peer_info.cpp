#include <fmt/format.h>

#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {

std::string PeerInfo::describe() const {
  return fmt::format("{} '{}'{} (pid {} on {})", role == Role::controller ? "controller" : "fluid", code_name,
                     code_version.empty() ? "" : " " + code_version, pid, host.empty() ? "?" : host);
}

}  // namespace kiln::bridge
