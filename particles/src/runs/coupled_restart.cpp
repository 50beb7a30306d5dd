#include "runs/coupled_restart.hpp"

namespace kiln::particles {

void write_coupled_restart(const std::filesystem::path& file, const CoupledRestart& r) {
  restart::write_file(file, particles_restart_format, r.at, [&](const h5::Group& root) {
    root.set_attribute("regular_output_s", r.regular_output_s);
    root.set_attribute("evaporated_kg", r.evaporated_kg);
    root.set_attribute("last_output_s", r.last_output_s);
    if (r.dem) dem::write_state(root.create_group("dem"), *r.dem, r.dem_extras);
    restart::write_arrays(root.create_group("thermal"), r.thermal);
    restart::write_arrays(root.create_group("fixed"), {{"position_m", r.fixed_xyz}});
    restart::write_arrays(root.create_group("books"), r.books);
    if (r.pending) restart::write_arrays(root.create_group("pending"), *r.pending);
  });
}

CoupledRestart read_coupled_restart(const std::filesystem::path& file) {
  CoupledRestart r;
  const auto f = restart::open_file(file, particles_restart_format, r.at);
  const auto& root = f.root();
  r.regular_output_s = root.double_attribute("regular_output_s");
  r.evaporated_kg = root.double_attribute("evaporated_kg");
  r.last_output_s = root.double_attribute("last_output_s");
  if (root.has("dem")) r.dem = dem::read_state(root.open_group("dem"), r.dem_extras);
  r.thermal = restart::read_arrays(root.open_group("thermal"));
  r.fixed_xyz = restart::read_arrays(root.open_group("fixed")).at("position_m");
  r.books = restart::read_arrays(root.open_group("books"));
  if (root.has("pending")) r.pending = restart::read_arrays(root.open_group("pending"));
  return r;
}

}  // namespace kiln::particles
