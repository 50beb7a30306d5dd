// Per-particle distributions: the moments of many draws against the distributions' analytical
// moments (five standard errors of the sample mean), the range they are truncated to, the scene
// forms and their refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "kiln/testing/error_of.hpp"
#include "state/distribution.hpp"

namespace kiln::particles {
namespace {

constexpr std::size_t draws = 200000;

Distribution read(const std::string& value, Range range = Range::positive()) {
  const auto scene = SceneFile::parse("[material]\nd = " + value + "\n", "distribution_test.toml");
  return Distribution::from_scene(scene.table("material"), "d", range);
}

std::vector<double> sample(const Distribution& d) {
  std::mt19937_64 rng(2024);
  std::vector<double> x(draws);
  for (auto& v : x) v = d.sample(rng);
  return x;
}

double mean_of(const std::vector<double>& x) {
  double s = 0;
  for (const double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double std_of(const std::vector<double>& x) {
  const double m = mean_of(x);
  double s = 0;
  for (const double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double standard_error(double sigma) { return sigma / std::sqrt(static_cast<double>(draws)); }

TEST(Distribution, PlainNumberAndMonodisperseAreConstant) {
  for (const auto& text : {std::string("0.003"), std::string(R"({ distribution = "monodisperse", value = 0.003 })")}) {
    const auto d = read(text);
    EXPECT_TRUE(d.constant()) << text;
    EXPECT_DOUBLE_EQ(d.mean(), 0.003);
    EXPECT_DOUBLE_EQ(d.upper_bound(), 0.003);
    const auto x = sample(d);
    EXPECT_TRUE(std::all_of(x.begin(), x.end(), [](double v) { return v == 0.003; })) << text;
  }
  EXPECT_DOUBLE_EQ(Distribution::fixed(2.5).mean(), 2.5);
}

TEST(Distribution, UniformHasMeanAndVarianceOfTheInterval) {
  const double a = 2e-3, b = 5e-3, sigma = (b - a) / std::sqrt(12.0);
  const auto d = read(R"({ distribution = "uniform", min = 2e-3, max = 5e-3 })");
  const auto x = sample(d);
  EXPECT_FALSE(d.constant());
  EXPECT_DOUBLE_EQ(d.mean(), 0.5 * (a + b));
  EXPECT_DOUBLE_EQ(d.upper_bound(), b);
  EXPECT_NEAR(mean_of(x), 0.5 * (a + b), 5 * standard_error(sigma));
  EXPECT_NEAR(std_of(x) / sigma, 1.0, 0.01);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), a);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), b);
}

TEST(Distribution, NormalHasItsMeanAndStdAndStaysInTheRange) {
  const auto wide = read(R"({ distribution = "normal", mean = 1.0, std = 0.1 })");
  const auto x = sample(wide);
  EXPECT_NEAR(mean_of(x), 1.0, 5 * standard_error(0.1));
  EXPECT_NEAR(std_of(x) / 0.1, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(wide.upper_bound(), 1.0 + 6 * 0.1);
  // mean 0.1, std 0.1 in (0, 0.15]: every draw inside, the upper bound is the range's end
  const auto truncated = read(R"({ distribution = "normal", mean = 0.1, std = 0.1 })", Range::left_open(0.0, 0.15));
  const auto y = sample(truncated);
  EXPECT_GT(*std::min_element(y.begin(), y.end()), 0.0);
  EXPECT_LE(*std::max_element(y.begin(), y.end()), 0.15);
  EXPECT_DOUBLE_EQ(truncated.upper_bound(), 0.15);
}

TEST(Distribution, LogNormalHasItsMedianGeometricStdAndMean) {
  const double median = 3e-3, g = 1.2, s = std::log(g);
  const auto d = read(R"({ distribution = "log_normal", median = 3e-3, geometric_std = 1.2 })");
  auto x = sample(d);
  std::vector<double> logs(x.size());
  std::transform(x.begin(), x.end(), logs.begin(), [](double v) { return std::log(v); });
  EXPECT_NEAR(mean_of(logs), std::log(median), 5 * standard_error(s));
  EXPECT_NEAR(std_of(logs) / s, 1.0, 0.01);
  // the mean of a log-normal variable: median exp(s^2 / 2)
  const double mean = median * std::exp(0.5 * s * s);
  EXPECT_DOUBLE_EQ(d.mean(), mean);
  EXPECT_NEAR(mean_of(x), mean, 5 * standard_error(mean * std::sqrt(std::exp(s * s) - 1)));
  std::nth_element(x.begin(), x.begin() + draws / 2, x.end());
  EXPECT_NEAR(x[draws / 2] / median, 1.0, 0.005);
  EXPECT_DOUBLE_EQ(d.upper_bound(), median * std::pow(g, 6));
}

TEST(Distribution, DiscreteDrawsValuesInProportionToTheirWeights) {
  const auto d = read(R"({ distribution = "discrete", values = [1.0, 2.0, 4.0], weights = [1, 2, 1] })");
  const auto x = sample(d);
  const double p2 = static_cast<double>(std::count(x.begin(), x.end(), 2.0)) / draws;
  const double p4 = static_cast<double>(std::count(x.begin(), x.end(), 4.0)) / draws;
  EXPECT_NEAR(p2, 0.5, 5 * std::sqrt(0.25 / draws));
  EXPECT_NEAR(p4, 0.25, 5 * std::sqrt(0.25 * 0.75 / draws));
  EXPECT_EQ(std::count(x.begin(), x.end(), 1.0) + std::count(x.begin(), x.end(), 2.0) +
                std::count(x.begin(), x.end(), 4.0),
            static_cast<std::ptrdiff_t>(draws));
  EXPECT_DOUBLE_EQ(d.mean(), (1.0 + 2 * 2.0 + 4.0) / 4);
  EXPECT_DOUBLE_EQ(d.upper_bound(), 4.0);
  // without weights: equal numbers
  EXPECT_DOUBLE_EQ(read(R"({ distribution = "discrete", values = [1.0, 2.0] })").mean(), 1.5);
}

std::string refusal(const std::string& value) {
  return kiln::testing::error_of([&] { (void)read(value); });
}

TEST(Distribution, RefusesInconsistentTables) {
  const struct {
    std::string value, message;
  } cases[] = {
      {R"({ distribution = "uniform", min = 2.0, max = 1.0 })", "must not be below min"},
      {R"({ distribution = "log_normal", median = 1.0, geometric_std = 0.5 })", "geometric_std"},
      {R"({ distribution = "discrete", values = [] })", "needs at least one value"},
      {R"({ distribution = "discrete", values = [1.0, 2.0], weights = [0, 0] })", "must not all be zero"},
      {R"({ distribution = "gamma", value = 1.0 })", "distribution"},
      {"-1.0", "d"},
      {R"({ distribution = "uniform", min = -1.0, max = 1.0 })", "min"},
  };
  for (const auto& c : cases) {
    const auto m = refusal(c.value);
    EXPECT_NE(m, "no error") << c.value;
    EXPECT_NE(m.find(c.message), std::string::npos) << c.value << ": " << m;
    EXPECT_NE(m.find("distribution_test.toml:2"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace kiln::particles
