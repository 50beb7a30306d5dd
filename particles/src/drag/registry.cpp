// The only file of particles/ to edit when a drag law is added (the law itself goes into common,
// kiln/correlations/drag.hpp: docs/developing.md, "Adding a drag law").
#include "drag/drag_law.hpp"

namespace kiln::particles {

namespace {

/// Ganser's law with the particle's sphericity ([drag] sphericity, default 1: a sphere).
class Ganser final : public DragLawBatch<Ganser> {
 public:
  explicit Ganser(const Params& p)
      : shape_(drag::ganser_shape(p.number_or("sphericity", 1.0, Range::left_open(0.0, 1.0)))) {}
  [[nodiscard]] double one(const DragSample& s) const {
    return drag::beta_from_cd_re(drag::ganser_cd_re(particle_reynolds(s), shape_), s.gas_viscosity_Pa_s, s.diameter_m);
  }

 private:
  drag::GanserShape shape_;
};

template <double (*Beta)(double, double, double, double)>
constexpr auto correlation = make<CorrelationDrag<Beta>, DragLaw>;

constexpr ModelEntry<DragLaw> laws[] = {
    {"schiller_naumann", "Schiller & Naumann 1933; Li-Mason 2002 eq. 5, rocky seed eq. 20 (single sphere, dilute)", "",
     "model = \"schiller_naumann\"", correlation<drag::schiller_naumann_beta>},
    {"di_felice", "Di Felice 1994, Int. J. Multiphase Flow 20, 153, eq. 3 and 8 (voidage function eps^-chi)", "",
     "model = \"di_felice\"", correlation<drag::di_felice_beta>},
    {"richardson_zaki",
     "Li & Mason 2002 eq. 6-7: Cd_s eps^-n with n from Gibilaro et al. 1985 (improved Ergun); model-A form eps F_D", "",
     "model = \"richardson_zaki\"", correlation<drag::richardson_zaki_beta>},
    {"gidaspow", "Gidaspow 1994, eq. 5.67-5.68: Ergun 1952 below eps = 0.8, Wen & Yu 1966 above", "",
     "model = \"gidaspow\"", correlation<drag::gidaspow_beta>},
    {"wen_yu", "Wen & Yu 1966; Gidaspow 1994 eq. 5.68, rocky seed eq. 26 (eps >= 0.8)", "", "model = \"wen_yu\"",
     correlation<drag::wen_yu_beta>},
    {"huilin_gidaspow", "Lu Huilin & Gidaspow 2003, Ind. Eng. Chem. Res. 42, 2390; rocky seed eq. 25-28 (smooth blend)",
     "", "model = \"huilin_gidaspow\"", correlation<drag::huilin_gidaspow_beta>},
    {"ganser", "Ganser 1993, Powder Technol. 77, 143; rocky seed eq. 22-24 (isometric non-spherical, no wall)",
     "sphericity [-] (1): surface of the volume-equivalent sphere / particle surface, (0, 1]",
     "model = \"ganser\"\nsphericity = 0.806", make<Ganser, DragLaw>},
    {"morsi_alexander", "Morsi & Alexander 1972, J. Fluid Mech. 55, 193, Table 1 (piecewise standard drag curve)", "",
     "model = \"morsi_alexander\"", correlation<drag::morsi_alexander_beta>},
};

}  // namespace

std::span<const ModelEntry<DragLaw>> drag_laws() { return laws; }

}  // namespace kiln::particles
