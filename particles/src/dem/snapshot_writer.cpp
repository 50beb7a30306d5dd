#include "dem/snapshot_writer.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>
#include <string_view>

#include "kiln/io/text_file.hpp"

namespace kiln::particles::dem {

namespace {
const std::vector<std::string> vector_fields{"velocity_m_per_s", "angular_velocity_rad_per_s"};
}

SnapshotWriter::SnapshotWriter(const std::filesystem::path& dir, const std::string& stem, bool append)
    : h5_path_(dir / (stem + ".h5")),
      xmf_path_(dir / (stem + ".xmf")),
      file_(append ? h5::File::open_write(h5_path_) : h5::File::create(h5_path_)),
      snapshots_(append ? file_.root().open_group("snapshots") : file_.root().create_group("snapshots")) {
  if (append) read_frames();
  write_xdmf();
}

// The frames already in the file, for the XDMF index of the whole run.
void SnapshotWriter::read_frames() {
  for (const auto& name : snapshots_.children()) {
    const auto g = snapshots_.open_group(name);
    Frame f{name, g.double_attribute("time_s"), g.read_doubles("radius_m").size(), {"radius_m", "id"}, vector_fields};
    if (g.has("temperature_K")) f.scalars.push_back("temperature_K");  // then the extra fields, in name order
    if (g.has("force_N")) f.vectors.push_back("force_N");
    for (const auto& field : g.children())
      if (field != "position_m" && field != "contacts" && std::ranges::find(f.scalars, field) == f.scalars.end() &&
          std::ranges::find(f.vectors, field) == f.vectors.end() &&
          std::ranges::find(vector_fields, field) == vector_fields.end())
        f.scalars.push_back(field);
    frames_.push_back(std::move(f));
  }
}

void SnapshotWriter::write(const DemSystem& dem, const std::vector<SnapshotField>& extra) {
  Frame f;
  f.group = fmt::format("{:06d}", frames_.empty() ? 0 : std::stoul(frames_.back().group) + 1);
  f.time = dem.time();
  f.count = dem.size();
  // position, velocity, angular velocity (3 each), radius, id, temperature and the extra fields
  file_.reserve((12 + extra.size()) * f.count * sizeof(double));
  const auto g = snapshots_.create_group(f.group);
  g.set_attribute("time_s", dem.time());
  const std::size_t n = dem.size();
  std::vector<double> pos(3 * n), vel(3 * n), omega(3 * n), radius(n), temperature(n);
  std::vector<std::int64_t> id(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = dem.position(i), v = dem.velocity(i), w = dem.omega(i);
    pos[3 * i] = x.x; pos[3 * i + 1] = x.y; pos[3 * i + 2] = x.z;
    vel[3 * i] = v.x; vel[3 * i + 1] = v.y; vel[3 * i + 2] = v.z;
    omega[3 * i] = w.x; omega[3 * i + 1] = w.y; omega[3 * i + 2] = w.z;
    radius[i] = dem.radius(i);
    temperature[i] = dem.temperature(i);
    id[i] = dem.id(i);
  }
  g.write("position_m", pos, {n, 3}, "m");
  g.write("velocity_m_per_s", vel, {n, 3}, "m/s");
  g.write("angular_velocity_rad_per_s", omega, {n, 3}, "rad/s");
  g.write("radius_m", radius, {n}, "m");
  g.write("id", id, {n});
  f.vectors = vector_fields;
  f.scalars = {"radius_m", "id"};
  if (dem.has_temperatures() || !extra.empty()) {
    g.write("temperature_K", temperature, {n}, "K");
    f.scalars.push_back("temperature_K");
  }
  for (const auto& e : extra) {
    g.write(e.name, e.values, {n});
    f.scalars.push_back(e.name);
  }
  if (dem.contact_output()) write_contacts(dem, g, f);
  frames_.push_back(f);
  file_.flush();
  append_xdmf(frames_.back());
}

// [dem] output_contacts: each particle's total force of the last step (a vector field of the index)
// and the group "contacts" with every touching pair and particle-wall contact (not in the index:
// they are not per particle).
void SnapshotWriter::write_contacts(const DemSystem& dem, const h5::Group& g, Frame& f) const {
  const std::size_t n = dem.size();
  std::vector<double> force(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = dem.force(i);
    force[3 * i] = q.x; force[3 * i + 1] = q.y; force[3 * i + 2] = q.z;
  }
  g.write("force_N", force, {n, 3}, "N");
  f.vectors.push_back("force_N");
  const auto c = g.create_group("contacts");
  const auto pairs = dem.pair_contacts();
  std::vector<std::int64_t> ids(2 * pairs.size());
  std::vector<double> overlap(pairs.size()), fn(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ids[2 * k] = pairs[k].id_a;
    ids[2 * k + 1] = pairs[k].id_b;
    overlap[k] = pairs[k].overlap_m;
    fn[k] = pairs[k].normal_force_N;
  }
  c.write("pair_ids", ids, {pairs.size(), 2});
  c.write("pair_overlap_m", overlap, {pairs.size()}, "m");
  c.write("pair_normal_force_N", fn, {pairs.size()}, "N");
  const auto walls = dem.wall_contacts();
  std::vector<std::int64_t> wall_id(walls.size()), wall(walls.size());
  std::vector<double> w_overlap(walls.size()), w_fn(walls.size());
  for (std::size_t k = 0; k < walls.size(); ++k) {
    wall_id[k] = walls[k].id;
    wall[k] = walls[k].wall;
    w_overlap[k] = walls[k].overlap_m;
    w_fn[k] = walls[k].normal_force_N;
  }
  c.write("wall_particle_ids", wall_id, {walls.size()});
  c.write("wall_index", wall, {walls.size()});
  c.write("wall_overlap_m", w_overlap, {walls.size()}, "m");
  c.write("wall_normal_force_N", w_fn, {walls.size()}, "N");
}

// Every time is one grid named "particles" (a block name must not change with the time), and the HDF5
// file is named by its absolute path: ParaView's Xdmf3 readers append a relative name to the .xmf path
// up to its last '/', which for an index opened by a bare relative name reads "particles.xmfparticles.h5"
// (cases/runner/run_xdmf.py says more).
std::string SnapshotWriter::frame_xml(const Frame& f) const {
  const std::string h5 = std::filesystem::absolute(h5_path_).lexically_normal().string();
  const std::string base = fmt::format("{}:/snapshots/{}/", h5, f.group);
  auto item = [&](const std::string& name, bool vector, bool integer) {
    return fmt::format("<DataItem Dimensions=\"{}{}\" NumberType=\"{}\" Precision=\"8\" Format=\"HDF\">{}{}</DataItem>",
                       f.count, vector ? " 3" : "", integer ? "Int" : "Float", base, name);
  };
  std::string x = fmt::format("   <Grid Name=\"particles\" GridType=\"Uniform\">\n    <Time Value=\"{:.9g}\"/>\n", f.time);
  x += fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", f.count);
  x += "    <Geometry GeometryType=\"XYZ\">" + item("position_m", true, false) + "</Geometry>\n";
  for (const auto& v : f.vectors)
    x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Vector\" Center=\"Node\">{}</Attribute>\n", v,
                     item(v, true, false));
  for (const auto& sc : f.scalars)
    x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">{}</Attribute>\n", sc,
                     item(sc, false, sc == "id"));
  x += "   </Grid>\n";
  return x;
}

namespace {
constexpr std::string_view xdmf_head =
    "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
constexpr std::string_view xdmf_tail = "  </Grid>\n </Domain>\n</Xdmf>\n";
}  // namespace

// The whole index, once: at the start (with the frames of a continued run), atomically.
void SnapshotWriter::write_xdmf() {
  std::string x(xdmf_head);
  for (const auto& f : frames_) x += frame_xml(f);
  tail_at_ = x.size();
  x += xdmf_tail;
  replace_text_file(xmf_path_, x);
}

// A new frame overwrites the closing tags and writes them again after itself: each snapshot costs
// its own frame, not the whole index (which grew with the square of the snapshot count). Between two
// writes the file is a complete index; a run killed inside one leaves it cut (the frames of
// particles.h5 are all there: a continued run writes the index afresh).
void SnapshotWriter::append_xdmf(const Frame& f) {
  if (!xmf_.is_open()) {
    xmf_.open(xmf_path_, std::ios::in | std::ios::out | std::ios::binary);
    if (!xmf_) throw std::runtime_error("cannot open " + xmf_path_.string() + " to append a snapshot");
  }
  const std::string x = frame_xml(f);
  xmf_.seekp(static_cast<std::streamoff>(tail_at_));
  xmf_.write(x.data(), static_cast<std::streamsize>(x.size()));
  xmf_.write(xdmf_tail.data(), static_cast<std::streamsize>(xdmf_tail.size()));
  xmf_.flush();
  if (!xmf_) throw std::runtime_error("cannot write " + xmf_path_.string());
  tail_at_ += x.size();
}

}  // namespace kiln::particles::dem
