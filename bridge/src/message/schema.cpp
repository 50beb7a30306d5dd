#include "message/schema.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge::wire {

namespace {

struct Problems {
  std::vector<std::string> missing, mismatched, unsupported;
};

std::string names(const std::vector<FieldSpec>& v) {
  std::vector<std::string> n;
  for (const auto& f : v) n.push_back(f.name);
  return n.empty() ? "nothing" : fmt::format("{}", fmt::join(n, ", "));
}

/// Fields `reader` reads that `writer` writes, checked for agreement.
std::vector<FieldSpec> match(const std::vector<FieldRead>& reads, const std::vector<FieldSpec>& writes,
                             const std::string& reader, const std::string& writer, Problems& p) {
  std::vector<FieldSpec> out;
  for (const auto& r : reads) {
    const auto it = std::ranges::find(writes, r.field.name, &FieldSpec::name);
    if (it == writes.end()) {
      if (r.need == Need::required)
        p.missing.push_back(fmt::format("{} requires {}, which {} does not write (it writes {})", reader,
                                        describe(r.field), writer, names(writes)));
      continue;
    }
    if (it->location != r.field.location || it->components != r.field.components || it->unit != r.field.unit) {
      p.mismatched.push_back(fmt::format("{} reads {} but {} writes {}{}", reader, describe(r.field), writer, describe(*it),
                                         it->unit != r.field.unit
                                             ? " (unit texts are compared byte for byte: the catalogue spells powers "
                                               "as digits, kg/m3, kg/(m3 s), PROTOCOL.md section 5)"
                                             : ""));
      continue;
    }
    if (it->location != Location::cell) {
      p.unsupported.push_back(fmt::format("{}: particle-located fields are reserved, protocol version 1 exchanges "
                                          "cell fields only", r.field.name));
      continue;
    }
    out.push_back(*it);
  }
  return out;
}

}  // namespace

void check_offer(const FieldOffer& offer, std::string_view side) {
  auto check_one = [&](const FieldSpec& f, std::set<std::string>& seen, std::string_view list) {
    if (f.name.empty()) throw BridgeError(ErrorCode::bad_settings, "", fmt::format("{} {} a field without a name", side, list));
    if (f.components == 0)
      throw BridgeError(ErrorCode::bad_settings, "", fmt::format("{} {} '{}' with 0 components", side, list, f.name));
    if (!seen.insert(f.name).second)
      throw BridgeError(ErrorCode::bad_settings, "", fmt::format("{} {} '{}' twice", side, list, f.name));
  };
  std::set<std::string> w, r;
  for (const auto& f : offer.writes) check_one(f, w, "writes");
  for (const auto& f : offer.reads) check_one(f.field, r, "reads");
}

Schema negotiate(const Negotiation& n, Scheme scheme, std::uint16_t version, const Liveness& liveness) {
  Problems p;
  Schema s;
  s.version = version;
  s.scheme = scheme;
  s.liveness = liveness;
  s.controller_writes = match(n.fluid.reads, n.controller.writes, n.fluid_name, n.controller_name, p);
  s.fluid_writes = match(n.controller.reads, n.fluid.writes, n.controller_name, n.fluid_name, p);
  if (!p.missing.empty() || !p.mismatched.empty() || !p.unsupported.empty()) {
    std::vector<std::string> all = p.missing;
    all.insert(all.end(), p.mismatched.begin(), p.mismatched.end());
    all.insert(all.end(), p.unsupported.begin(), p.unsupported.end());
    const ErrorCode code = !p.missing.empty()      ? ErrorCode::missing_field
                           : !p.mismatched.empty() ? ErrorCode::schema_mismatch
                                                   : ErrorCode::unsupported;
    throw BridgeError(code, "", fmt::format("{}", fmt::join(all, "; ")));
  }
  return s;
}

}  // namespace kiln::bridge::wire
