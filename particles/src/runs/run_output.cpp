#include "runs/run_output.hpp"

#include <filesystem>

#include "kiln/io/output_error.hpp"

namespace kiln::particles {

RunFolder prepare_output_dir(const RunOptions& options) {
  RunFolder folder(options.output_dir, "particles", "kiln-particles");
  const auto copy = options.output_dir / "scene.toml";
  std::error_code ec;
  if (std::filesystem::exists(copy) && std::filesystem::equivalent(copy, options.scene_file)) return folder;
  std::filesystem::copy_file(options.scene_file, copy, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw write_failed(copy, ec.value(), "copying the scene");
  return folder;
}

}  // namespace kiln::particles
