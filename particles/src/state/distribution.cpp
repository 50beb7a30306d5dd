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

Distribution Distribution::from_scene(const Params& p, std::string_view key, Range range) {
  Distribution d;
  d.range_ = range;
  if (!p.has(key)) p.fail(key, "missing; expected a number or a distribution table");
  if (p.is_table(key)) {
    const auto t = p.optional_table(key);
    const std::string kind = t->choice("distribution", {"monodisperse", "uniform", "normal", "log_normal", "discrete"});
    if (kind == "monodisperse") {
      d.a_ = t->number("value", range);
    } else if (kind == "uniform") {
      d.kind_ = Kind::uniform;
      d.a_ = t->number("min", range);
      d.b_ = t->number("max", range);
      if (d.b_ < d.a_) t->fail("max", "must not be below min");
    } else if (kind == "normal") {
      d.kind_ = Kind::normal;
      d.a_ = t->number("mean", range);
      d.b_ = t->number("std", Range::non_negative());
    } else if (kind == "log_normal") {
      d.kind_ = Kind::log_normal;
      d.a_ = t->number("median", range);
      d.b_ = t->number("geometric_std", Range::at_least(1.0));
    } else {
      d.kind_ = Kind::discrete;
      d.values_ = t->numbers("values", range);
      if (d.values_.empty()) t->fail("values", "needs at least one value");
      d.weights_ = t->numbers_or("weights", std::vector<double>(d.values_.size(), 1.0), Range::non_negative(),
                                 d.values_.size());
      if (std::accumulate(d.weights_.begin(), d.weights_.end(), 0.0) <= 0) t->fail("weights", "must not all be zero");
    }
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
