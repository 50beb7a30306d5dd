#pragma once
// Particle snapshots: one HDF5 file with a group per snapshot (/snapshots/000000, ...) and an XDMF
// file beside it that ParaView opens directly (a temporal collection of Polyvertex grids). The XDMF
// file is rewritten after every snapshot, so a run that stops early leaves a readable pair.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::particles::dem {

/// An extra per-particle field (external order), e.g. moisture from ThermalCore.
struct SnapshotField {
  std::string name;  // dataset name with its unit, e.g. "moisture_dry_basis"
  std::vector<double> values;
};

class SnapshotWriter {
 public:
  /// Creates <dir>/<stem>.h5 and <dir>/<stem>.xmf; with `append` (a continued run) opens the
  /// existing file and numbers its snapshots on from the last one there.
  SnapshotWriter(const std::filesystem::path& dir, const std::string& stem = "particles", bool append = false);
  void write(const DemSystem& dem, const std::vector<SnapshotField>& extra = {});
  [[nodiscard]] std::size_t snapshots() const noexcept { return frames_.size(); }

 private:
  struct Frame {
    std::string group;
    double time = 0;
    std::size_t count = 0;
    std::vector<std::string> scalars, vectors;
  };
  std::filesystem::path h5_path_, xmf_path_;
  h5::File file_;
  h5::Group snapshots_;
  void write_contacts(const DemSystem& dem, const h5::Group& g, Frame& f) const;
  void write_xdmf();
  void append_xdmf(const Frame& f);
  void read_frames();

  std::vector<Frame> frames_;
  std::fstream xmf_;         // the index, open from the first appended frame on
  std::size_t tail_at_ = 0;  // byte offset of the closing tags in the index
  [[nodiscard]] std::string frame_xml(const Frame& f) const;
};

}  // namespace kiln::particles::dem
