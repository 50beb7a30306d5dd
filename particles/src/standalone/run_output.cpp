#include "standalone/run_output.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

namespace kiln::particles {

void prepare_output_dir(const RunOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", options.output_dir.string(), ec.message()));
  const auto copy = options.output_dir / "scene.toml";
  if (std::filesystem::exists(copy) && std::filesystem::equivalent(copy, options.scene_file)) return;
  std::filesystem::copy_file(options.scene_file, copy, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot copy the scene into '{}': {}", copy.string(), ec.message()));
}

}  // namespace kiln::particles
