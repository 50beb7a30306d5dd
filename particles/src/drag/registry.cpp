// The only file to edit when a drag law is added.
#include "drag/di_felice.hpp"
#include "drag/ganser.hpp"
#include "drag/gidaspow.hpp"
#include "drag/huilin_gidaspow.hpp"
#include "drag/morsi_alexander.hpp"
#include "drag/richardson_zaki.hpp"
#include "drag/schiller_naumann.hpp"
#include "drag/wen_yu.hpp"

namespace kiln::particles {

namespace {
constexpr ModelEntry<DragLaw> laws[] = {
    {"schiller_naumann", "Schiller & Naumann 1933; Li-Mason 2002 eq. 5, rocky seed eq. 20 (single sphere, dilute)", "",
     "model = \"schiller_naumann\"", make<SchillerNaumann, DragLaw>},
    {"di_felice", "Di Felice 1994, Int. J. Multiphase Flow 20, 153, eq. 3 and 8 (voidage function eps^-chi)", "",
     "model = \"di_felice\"", make<DiFelice, DragLaw>},
    {"richardson_zaki",
     "Li & Mason 2002 eq. 6-7: Cd_s eps^-n with n from Gibilaro et al. 1985 (improved Ergun); model-A form eps F_D", "",
     "model = \"richardson_zaki\"", make<RichardsonZaki, DragLaw>},
    {"gidaspow", "Gidaspow 1994, eq. 5.67-5.68: Ergun 1952 below eps = 0.8, Wen & Yu 1966 above", "",
     "model = \"gidaspow\"", make<Gidaspow, DragLaw>},
    {"wen_yu", "Wen & Yu 1966; Gidaspow 1994 eq. 5.68, rocky seed eq. 26 (eps >= 0.8)", "", "model = \"wen_yu\"",
     make<WenYu, DragLaw>},
    {"huilin_gidaspow", "Lu Huilin & Gidaspow 2003, Ind. Eng. Chem. Res. 42, 2390; rocky seed eq. 25-28 (smooth blend)",
     "", "model = \"huilin_gidaspow\"", make<HuilinGidaspow, DragLaw>},
    {"ganser", "Ganser 1993, Powder Technol. 77, 143; rocky seed eq. 22-24 (isometric non-spherical, no wall)",
     "sphericity [-] (1): surface of the volume-equivalent sphere / particle surface, (0, 1]",
     "model = \"ganser\"\nsphericity = 0.806", make<Ganser, DragLaw>},
    {"morsi_alexander", "Morsi & Alexander 1972, J. Fluid Mech. 55, 193, Table 1 (piecewise standard drag curve)", "",
     "model = \"morsi_alexander\"", make<MorsiAlexander, DragLaw>},
};
}  // namespace

std::span<const ModelEntry<DragLaw>> drag_laws() { return laws; }

}  // namespace kiln::particles
