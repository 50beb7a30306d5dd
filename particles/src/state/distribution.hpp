#pragma once
// A scalar property drawn per particle (diameter, initial moisture, ...). In a scene either a plain
// number (every particle the same) or a table:
//   { distribution = "monodisperse", value = x }
//   { distribution = "uniform", min = a, max = b }
//   { distribution = "normal", mean = m, std = s }              (truncated to the allowed range)
//   { distribution = "log_normal", median = m, geometric_std = g }  (g > 1; ln-space std = ln g)
//   { distribution = "discrete", values = [...], weights = [...] }  (weights by number)
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles {

class Distribution;

/// A row of the registry of distributions (`distribution = "..."`), listed by --list-models.
struct DistributionEntry {
  std::string_view name;
  std::string_view reference;
  std::string_view parameters;
  std::string_view example;  // a key of some particle table
  void (*read)(const Params& table, Range range, Distribution& d);
};

class Distribution {
 public:
  /// The registry: one row per `distribution = "..."`.
  static std::span<const DistributionEntry> kinds();
  /// Reads `key` of `p` as a number or a distribution table; every drawn value must be in `range`.
  static Distribution from_scene(const Params& p, std::string_view key, Range range);
  static Distribution fixed(double value);

  [[nodiscard]] double sample(std::mt19937_64& rng) const;
  [[nodiscard]] double mean() const;
  /// Every draw gives the same value (a plain number or monodisperse).
  [[nodiscard]] bool constant() const noexcept { return kind_ == Kind::fixed; }
  /// The largest value it can produce (for packing and time-step checks).
  [[nodiscard]] double upper_bound() const;

 private:
  enum class Kind { fixed, uniform, normal, log_normal, discrete };
  static void read_monodisperse(const Params& t, Range range, Distribution& d);
  static void read_uniform(const Params& t, Range range, Distribution& d);
  static void read_normal(const Params& t, Range range, Distribution& d);
  static void read_log_normal(const Params& t, Range range, Distribution& d);
  static void read_discrete(const Params& t, Range range, Distribution& d);
  Kind kind_ = Kind::fixed;
  double a_ = 0, b_ = 0;
  std::vector<double> values_, weights_;
  Range range_;
};

}  // namespace kiln::particles
