#pragma once
// A scripted controller for the coupled-run tests: it plays kiln-particles' part of the protocol
// with sources chosen by the test (uniform, or computed from the gas it received), in either
// scheme, and lets the test look at the gas of every window.
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "kiln/bridge/controller.hpp"
#include "output/run.hpp"

namespace kiln::fluid::testing {

struct Script {
  int windows = 4;
  double window_s = 0.1;
  /// The sources of window k, computed from the gas of window k. In the parallel scheme they go out
  /// with WINDOW k + 1; k = -1 is the initial estimate sent with WINDOW 0 (gas == nullptr then).
  std::function<void(int k, const bridge::Fields* gas, bridge::Outbox& out)> sources;
  /// Sees the gas of window k as soon as it arrived (checks, faults).
  std::function<void(int k, const bridge::Fields& gas)> observe;
};

/// Runs the windows on an accepted controller, then GOODBYE.
void drive(bridge::Controller& controller, const Script& script);

/// Sets every value of `name` to `value` when the schema exchanges it.
void fill(bridge::Outbox& out, std::string_view name, double value);

/// The offer of a particle side with drag, gas heat transfer and (optionally) drying, as
/// kiln-particles makes it (particles/src/coupling/exchange_fields.cpp).
bridge::FieldOffer particle_like_offer(bool drag, bool heat, bool drying);

/// A closed 0.1 m box of still gas at 300 K, Y = 0.01 (4 x 4 x 4 cells, adiabatic walls, density
/// 1.2 kg/m3, c_p 1006 J/(kg K)), [run] mode = "coupled", snapshots every 0.2 s.
std::string closed_box_scene(std::string_view scheme);

/// Writes `text` to DIR/scene.toml and returns the path.
std::filesystem::path write_scene(const std::filesystem::path& dir, const std::string& text);

/// run_coupled on a thread of the test (the controller runs on the test's own thread).
class FluidThread {
 public:
  FluidThread(const std::filesystem::path& scene, const std::filesystem::path& out);
  ~FluidThread();
  /// Joins; the exit code, or -1 with error() set when run_coupled threw.
  int join();
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  RunOptions options_;
  int code_ = -1;
  std::string error_;
  std::thread thread_;
};

/// The CSV file as rows of numbers, with the header.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] double at(std::size_t row, std::string_view column) const;
};
Table read_csv(const std::filesystem::path& file);

}  // namespace kiln::fluid::testing
