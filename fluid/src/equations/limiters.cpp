#include "equations/limiters.hpp"

#include <array>

#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

namespace {
constexpr std::array<Limiter, 5> table{{
    {"upwind", "first-order upwind (psi = 0)", limiter_upwind},
    {"van_leer", "van Leer, J. Comput. Phys. 14 (1974) 361", limiter_van_leer},
    {"minmod", "Roe, Annu. Rev. Fluid Mech. 18 (1986) 337", limiter_minmod},
    {"mc", "van Leer, J. Comput. Phys. 23 (1977) 276 (monotonised central)", limiter_mc},
    {"superbee", "Roe, Lect. Appl. Math. 22 (1985) 163", limiter_superbee},
}};
}  // namespace

std::span<const Limiter> limiters() { return table; }

const Limiter& limiter_named(std::string_view name) { return entry_named(limiters(), "limiter", name); }

}  // namespace kiln::fluid
