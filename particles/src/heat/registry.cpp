// The only file to edit when a gas-particle transfer correlation is added.
#include "heat/gunn.hpp"
#include "heat/li_mason.hpp"
#include "heat/ranz_marshall.hpp"

namespace kiln::particles {

namespace {
constexpr ModelEntry<TransferCorrelation> correlations[] = {
    {"ranz_marshall", "Ranz & Marshall 1952; Li-Mason 2002 eq. 9 (heat) and eq. 32 (mass)", "",
     "model = \"ranz_marshall\"", make<RanzMarshall, TransferCorrelation>},
    {"li_mason", "Li & Mason 2002, Drying Technology 20, eqs. 12-14 (three Re branches, voidage exponent)",
     "voidage_exponent [-] (3.5): exponent n of eps^n", "model = \"li_mason\"\nvoidage_exponent = 3.5",
     make<LiMason, TransferCorrelation>},
    {"gunn", "Gunn 1978, Int. J. Heat Mass Transfer 21, 467, eq. 21 (beds, 0.35 <= eps <= 1)", "",
     "model = \"gunn\"", make<Gunn, TransferCorrelation>},
};
}  // namespace

std::span<const ModelEntry<TransferCorrelation>> transfer_correlations() { return correlations; }

}  // namespace kiln::particles
