#include "ode/cvode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <spdlog/spdlog.h>
#include <stdexcept>
#include <sundials/sundials_context.hpp>
#include <sundials/sundials_linearsolver.h>
#include <vector>

#include "ode/block_solver.hpp"

namespace kiln::particles {

namespace {

// Max norm of weighted components: ||x||_w = max_k |x_k w_k|.
realtype max_weighted_norm(N_Vector x, N_Vector w) {
  const realtype* xd = N_VGetArrayPointer(x);
  const realtype* wd = N_VGetArrayPointer(w);
  const sunindextype n = N_VGetLength(x);
  realtype m = 0;
  for (sunindextype k = 0; k < n; ++k) m = std::max(m, std::abs(xd[k] * wd[k]));
  return m;
}

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;

struct CvodeMemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

struct LinearSolverDeleter {
  void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};

Vector make_vector(std::size_t n, SUNContext ctx) {
  Vector v(N_VNew_Serial(static_cast<sunindextype>(n), ctx));
  if (!v) throw std::runtime_error("CVODE: cannot allocate a vector");
  v->ops->nvwrmsnorm = max_weighted_norm;  // clones inherit the operation
  return v;
}

/// CVODE's name of a return flag ("CV_TOO_MUCH_WORK"); CVodeGetReturnFlagName mallocs the text and
/// leaves freeing it to the caller.
std::string flag_name(int flag) {
  const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
  return name ? std::string(name.get()) : fmt::format("flag {}", flag);
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed with flag {} ({})", what, flag, flag_name(flag)));
}

class CvodeBatchIntegrator final : public BatchIntegrator {
 public:
  explicit CvodeBatchIntegrator(CvodeSettings s) : settings_(s) {}

  void integrate(OdeBatch& batch, double t0, double t1, std::span<double> y) override {
    if (t1 <= t0) return;
    batch_ = &batch;
    if (!memory_ || size_ != y.size()) allocate(batch, t0, y);
    solver_->set_batch(batch);
    if (needs_restart_ || std::abs(current_t_ - t0) > 1e-12 * std::max(1.0, std::abs(t0))) restart(t0, y);
    check(CVodeSetStopTime(memory_.get(), t1), "CVodeSetStopTime");
    check(CVodeSetUserData(memory_.get(), this), "CVodeSetUserData");
    double t = t0;
    int recoveries = 0;
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_.get()));
    while (t < t1) {
      const int flag = CVode(memory_.get(), t1, y_.get(), &t, CV_NORMAL);
      if (flag == CV_ROOT_RETURN) {
        ++stats_.root_stops;
        if (handle_roots(t1 - t)) {
          restart(t, {N_VGetArrayPointer(y_.get()), size_});
          check(CVodeSetStopTime(memory_.get(), t1), "CVodeSetStopTime");  // CVodeReInit clears it
        }
        continue;
      }
      // A jump of the gas between windows (a schedule, the coupled fluid) or a dry-out leaves
      // CVODE's history inconsistent; at tight tolerances its step then collapses. A fresh start
      // from the last accepted state heals that; a second failure in the same window is real.
      if ((flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) && recoveries < 2) {
        ++recoveries;
        restart(t, {N_VGetArrayPointer(y_.get()), size_});
        check(CVodeSetStopTime(memory_.get(), t1), "CVodeSetStopTime");
        continue;
      }
      if (flag < 0)
        throw std::runtime_error(fmt::format("CVODE failed at t = {:.6g} s in a window ending at {:.6g} s: {} "
                                             "(try a smaller [run] window_s or a looser rtol)",
                                             t, t1, flag_name(flag)));
    }
    const double* out = N_VGetArrayPointer(y_.get());
    std::copy(out, out + size_, y.begin());
    if (batch.end_of_window(y)) needs_restart_ = true;  // CVODE's history no longer matches y
    current_t_ = t1;
    collect_stats();
  }

  void reset() override { needs_restart_ = true; }
  [[nodiscard]] IntegrationStats stats() const override { return stats_; }

 private:
  static int rhs(realtype, N_Vector y, N_Vector ydot, void* self_ptr) {
    auto* self = static_cast<CvodeBatchIntegrator*>(self_ptr);
    self->batch_->derivatives({N_VGetArrayPointer(y), self->size_}, {N_VGetArrayPointer(ydot), self->size_});
    // A trial state CVODE tries (a moisture a round-off below zero, a particle of almost no mass) can
    // give derivatives that are not finite: a recoverable failure (a positive value) makes CVODE retry
    // with a smaller step instead of carrying the NaN into the solution (tests/extremes found a 1 um
    // bead drying out in 1500 K gas whose enthalpy became NaN this way).
    const double* d = N_VGetArrayPointer(ydot);
    return std::all_of(d, d + self->size_, [](double v) { return std::isfinite(v); }) ? 0 : 1;
  }

  static int roots(realtype, N_Vector y, realtype* g, void* self_ptr) {
    auto* self = static_cast<CvodeBatchIntegrator*>(self_ptr);
    self->batch_->roots({N_VGetArrayPointer(y), self->size_}, {g, self->root_count_});
    return 0;
  }

  void allocate(OdeBatch& batch, double t0, std::span<double> y) {
    size_ = y.size();
    root_count_ = batch.particles() * batch.roots_per_particle();
    context_ = std::make_unique<sundials::Context>();
    y_ = make_vector(size_, *context_);
    atol_ = make_vector(size_, *context_);
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_.get()));
    batch.absolute_tolerances({N_VGetArrayPointer(atol_.get()), size_});
    memory_.reset(CVodeCreate(CV_BDF, *context_));
    if (!memory_) throw std::runtime_error("CVODE: CVodeCreate failed");
    check(CVodeInit(memory_.get(), rhs, t0, y_.get()), "CVodeInit");
    check(CVodeSVtolerances(memory_.get(), settings_.relative_tolerance, atol_.get()), "CVodeSVtolerances");
    // CVODE's messages go to the log; failures it cannot recover from are thrown with context.
    check(CVodeSetErrHandlerFn(
              memory_.get(),
              [](int code, const char* module, const char* function, char* message, void*) {
                spdlog::debug("{} {} (flag {}): {}", module, function, code, message);
              },
              nullptr),
          "CVodeSetErrHandlerFn");
    check(CVodeSetMaxOrd(memory_.get(), settings_.max_order), "CVodeSetMaxOrd");
    check(CVodeSetMaxNumSteps(memory_.get(), settings_.max_steps_per_window), "CVodeSetMaxNumSteps");
    if (settings_.max_step_s > 0) check(CVodeSetMaxStep(memory_.get(), settings_.max_step_s), "CVodeSetMaxStep");
    if (root_count_ > 0) {
      check(CVodeRootInit(memory_.get(), static_cast<int>(root_count_), roots), "CVodeRootInit");
      check(CVodeSetNoInactiveRootWarn(memory_.get()), "CVodeSetNoInactiveRootWarn");
      root_info_.assign(root_count_, 0);
    }
    solver_ = std::make_unique<BlockSolver>(memory_.get(), *context_);
    solver_->set_batch(batch);
    solver_->attach();
    check(CVodeSetUserData(memory_.get(), this), "CVodeSetUserData");
    current_t_ = t0;
    needs_restart_ = false;
    counted_ = {};
  }

  void restart(double t, std::span<const double> y) {
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_.get()));
    collect_stats();
    check(CVodeReInit(memory_.get(), t, y_.get()), "CVodeReInit");
    counted_ = {};
    solver_->invalidate();
    current_t_ = t;
    needs_restart_ = false;
    ++stats_.restarts;
  }

  // Lets the batch act on every located crossing; true when some particle's state changed.
  bool handle_roots(double time_left) {
    check(CVodeGetRootInfo(memory_.get(), root_info_.data()), "CVodeGetRootInfo");
    const std::size_t per = batch_->roots_per_particle();
    const std::size_t states = batch_->states();
    double* y = N_VGetArrayPointer(y_.get());
    bool changed = false;
    for (std::size_t r = 0; r < root_count_; ++r) {
      if (root_info_[r] == 0) continue;
      const std::size_t particle = r / per;
      changed |= batch_->on_root(particle, r % per, root_info_[r], time_left, {y + particle * states, states});
    }
    return changed;
  }

  // CVODE's counters restart with CVodeReInit; add what was counted since the last restart.
  void collect_stats() {
    if (!memory_) return;
    long steps = 0, rhs = 0, etf = 0, ncf = 0;
    const long setups = solver_->jacobian_evaluations();
    CVodeGetNumSteps(memory_.get(), &steps);
    CVodeGetNumRhsEvals(memory_.get(), &rhs);
    CVodeGetNumErrTestFails(memory_.get(), &etf);
    CVodeGetNumNonlinSolvConvFails(memory_.get(), &ncf);
    stats_.steps += steps - counted_.steps;
    stats_.rhs_evaluations += rhs - counted_.rhs_evaluations;
    stats_.error_test_failures += etf - counted_.error_test_failures;
    stats_.nonlinear_failures += ncf - counted_.nonlinear_failures;
    stats_.jacobian_evaluations += setups - jacobians_counted_;
    jacobians_counted_ = setups;
    counted_ = {steps, rhs, 0, etf, ncf, 0, 0};
  }

  CvodeSettings settings_;
  OdeBatch* batch_ = nullptr;
  std::size_t size_ = 0;
  std::size_t root_count_ = 0;
  // Declaration order matters: CVODE memory goes first, then the solver, vectors and context.
  std::unique_ptr<sundials::Context> context_;
  Vector y_, atol_;
  std::unique_ptr<BlockSolver> solver_;
  std::unique_ptr<void, CvodeMemoryDeleter> memory_;
  std::vector<int> root_info_;
  double current_t_ = 0;
  bool needs_restart_ = true;
  IntegrationStats stats_;
  IntegrationStats counted_;
  long jacobians_counted_ = 0;  // the block solver counts across restarts
};

}  // namespace

CvodeFactory::CvodeFactory(const Params& p) {
  settings_.relative_tolerance = p.number_or("rtol", 1e-6, Range::closed(1e-14, 0.1));
  settings_.max_order = static_cast<int>(p.integer_or("max_order", 5, Range::closed(1, 5)));
  settings_.max_steps_per_window = p.integer_or("max_steps_per_window", 100000, Range::at_least(10));
  settings_.max_step_s = p.number_or("max_step_s", 0.0, Range::non_negative());
}

std::unique_ptr<BatchIntegrator> CvodeFactory::make() const { return std::make_unique<CvodeBatchIntegrator>(settings_); }

}  // namespace kiln::particles
