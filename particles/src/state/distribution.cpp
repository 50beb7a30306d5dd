#include "state/distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kiln::particles {

Distribution Distribution::fixed(double value) {
  Distribution d;
  d.a_ = value;
  return d;
}

void Distribution::read_monodisperse(const Params& t, Range range, Distribution& d) { d.a_ = t.number("value", range); }

void Distribution::read_uniform(const Params& t, Range range, Distribution& d) {
  d.kind_ = Kind::uniform;
  d.a_ = t.number("min", range);
  d.b_ = t.number("max", range);
  if (d.b_ < d.a_) t.fail("max", "must not be below min");
}

void Distribution::read_normal(const Params& t, Range range, Distribution& d) {
  d.kind_ = Kind::normal;
  d.a_ = t.number("mean", range);
  d.b_ = t.number("std", Range::non_negative());
}

void Distribution::read_log_normal(const Params& t, Range range, Distribution& d) {
  d.kind_ = Kind::log_normal;
  d.a_ = t.number("median", range);
  d.b_ = t.number("geometric_std", Range::at_least(1.0));
}

void Distribution::read_discrete(const Params& t, Range range, Distribution& d) {
  d.kind_ = Kind::discrete;
  d.values_ = t.numbers("values", range);
  if (d.values_.empty()) t.fail("values", "needs at least one value");
  d.weights_ =
      t.numbers_or("weights", std::vector<double>(d.values_.size(), 1.0), Range::non_negative(), d.values_.size());
  if (std::accumulate(d.weights_.begin(), d.weights_.end(), 0.0) <= 0) t.fail("weights", "must not all be zero");
}

std::span<const DistributionEntry> Distribution::kinds() {
  static constexpr DistributionEntry table[] = {
      {"monodisperse", "every particle the same", "value", "distribution = \"monodisperse\"\nvalue = 3.0e-3",
       read_monodisperse},
      {"uniform", "uniform between min and max", "min, max", "distribution = \"uniform\"\nmin = 2.0e-3\nmax = 4.0e-3",
       read_uniform},
      {"normal", "normal, truncated to the allowed range by rejection", "mean, std",
       "distribution = \"normal\"\nmean = 3.0e-3\nstd = 3.0e-4", read_normal},
      {"log_normal", "log-normal: ln x normal with median m and ln-space std ln g (g > 1)", "median, geometric_std",
       "distribution = \"log_normal\"\nmedian = 3.0e-3\ngeometric_std = 1.3", read_log_normal},
      {"discrete", "the given values with weights by number (default equal)", "values, weights",
       "distribution = \"discrete\"\nvalues = [2.0e-3, 4.0e-3]\nweights = [3.0, 1.0]", read_discrete},
  };
  return table;
}

Distribution Distribution::from_scene(const Params& p, std::string_view key, Range range) {
  Distribution d;
  d.range_ = range;
  if (!p.has(key)) p.fail(key, "missing; expected a number or a distribution table");
  if (p.is_table(key)) {
    const auto t = p.optional_table(key);
    entry_named(kinds(), "distribution", *t, "distribution").read(*t, range, d);
    t->reject_unread_keys();
    return d;
  }
  d.a_ = p.number(key, range);
  return d;
}

double Distribution::sample(std::mt19937_64& rng) const {
  auto clamp = [&](double x) {
    const double lo = std::isinf(range_.lo) ? x : range_.lo, hi = std::isinf(range_.hi) ? x : range_.hi;
    return std::clamp(x, lo, hi);
  };
  switch (kind_) {
    case Kind::fixed: return a_;
    case Kind::uniform: return std::uniform_real_distribution<double>(a_, b_)(rng);
    case Kind::normal: {
      std::normal_distribution<double> n(a_, b_);
      for (int tries = 0; tries < 100; ++tries) {  // truncation by rejection, clamped as last resort
        const double x = n(rng);
        if (range_.contains(x)) return x;
      }
      return clamp(a_);
    }
    case Kind::log_normal: {
      std::lognormal_distribution<double> n(std::log(a_), std::log(b_));
      return clamp(n(rng));
    }
    case Kind::discrete: {
      std::discrete_distribution<std::size_t> pick(weights_.begin(), weights_.end());
      return values_[pick(rng)];
    }
  }
  return a_;
}

double Distribution::mean() const {
  switch (kind_) {
    case Kind::uniform: return 0.5 * (a_ + b_);
    case Kind::log_normal: return a_ * std::exp(0.5 * std::pow(std::log(b_), 2));
    case Kind::discrete: {
      const double w = std::accumulate(weights_.begin(), weights_.end(), 0.0);
      return std::inner_product(values_.begin(), values_.end(), weights_.begin(), 0.0) / w;
    }
    default: return a_;
  }
}

double Distribution::upper_bound() const {
  switch (kind_) {
    case Kind::uniform: return b_;
    case Kind::normal: return std::isinf(range_.hi) ? a_ + 6 * b_ : std::min(range_.hi, a_ + 6 * b_);
    case Kind::log_normal: return std::isinf(range_.hi) ? a_ * std::pow(b_, 6) : range_.hi;
    case Kind::discrete: return *std::max_element(values_.begin(), values_.end());
    default: return a_;
  }
}

}  // namespace kiln::particles
