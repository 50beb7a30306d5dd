#include "linear_solvers/stencil.hpp"

#include <algorithm>
#include <cmath>

#include "grid/ghosts.hpp"

namespace kiln::fluid {

void Stencil7::resize(const Layout& l) {
  layout = l;
  rows.assign(l.size, StencilRow{});
}

namespace {

inline double row_sum(const Stencil7& s, const double* x, std::size_t p) {
  const auto& l = s.layout;
  const auto sx = static_cast<std::size_t>(l.stride[0]);
  const auto sy = static_cast<std::size_t>(l.stride[1]);
  const auto sz = static_cast<std::size_t>(l.stride[2]);
  const auto& a = s.rows[p].a;
  return a[0] * x[p - sx] + a[1] * x[p + sx] + a[2] * x[p - sy] + a[3] * x[p + sy] + a[4] * x[p - sz] +
         a[5] * x[p + sz];
}

// y = A x on active rows (0 elsewhere); x must have its periodic ghosts filled.
void apply(const Stencil7& s, const std::vector<double>& x, std::vector<double>& y) {
  const auto& l = s.layout;
  for_each_row(l, [&](int, int, std::size_t p0) {
    for (int i = 0; i < l.n[0]; ++i) {
      const std::size_t p = p0 + static_cast<std::size_t>(i);
      y[p] = s.rows[p].ap != 0.0 ? s.rows[p].ap * x[p] - row_sum(s, x.data(), p) : 0.0;
    }
  });
}

double dot_active(const Stencil7& s, const std::vector<double>& x, const std::vector<double>& y) {
  const auto& l = s.layout;
  double sum = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : sum) schedule(static) if (worth_threads(s.layout))
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j) {
      const auto p0 = static_cast<std::size_t>(l.at(0, j, k));
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t p = p0 + static_cast<std::size_t>(i);
        if (s.rows[p].ap != 0.0) sum += x[p] * y[p];
      }
    }
  return sum;
}

}  // namespace

SolveReport solve_gauss_seidel(const Stencil7& s, std::vector<double>& x, const std::array<bool, 3>& periodic,
                               double tolerance, int max_sweeps) {
  const auto& l = s.layout;
  SolveReport rep;
  const bool any_periodic = periodic[0] || periodic[1] || periodic[2];
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    double change = 0.0;
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for collapse(2) reduction(max : change) schedule(static) if (worth_threads(s.layout))
      for (int k = 0; k < l.n[2]; ++k)
        for (int j = 0; j < l.n[1]; ++j) {
          const int i0 = (j + k + colour) & 1;
          const auto p0 = static_cast<std::size_t>(l.at(0, j, k));
          for (int i = i0; i < l.n[0]; i += 2) {
            const std::size_t p = p0 + static_cast<std::size_t>(i);
            const StencilRow& r = s.rows[p];
            if (r.ap == 0.0) continue;
            const double xn = (r.b + row_sum(s, x.data(), p)) / r.ap;
            change = std::max(change, std::abs(xn - x[p]));
            x[p] = xn;
          }
        }
      if (any_periodic) fill_periodic(l, periodic, x);
    }
    rep.iterations = sweep + 1;
    rep.residual = change;
    if (change <= tolerance) {
      rep.converged = true;
      break;
    }
  }
  return rep;
}

SolveReport solve_bicgstab(const Stencil7& s, std::vector<double>& x, const std::array<bool, 3>& periodic,
                           double tolerance, int max_iterations) {
  const auto& l = s.layout;
  const std::size_t n = l.size;
  std::vector<double> r(n, 0.0), r0(n), pv(n, 0.0), v(n, 0.0), sv(n, 0.0), t(n, 0.0), ph(n, 0.0), sh(n, 0.0);
  fill_periodic(l, periodic, x);
  apply(s, x, t);
  std::vector<double> b(n, 0.0);
  for (std::size_t p = 0; p < n; ++p) b[p] = s.rows[p].b;
  for (std::size_t p = 0; p < n; ++p) r[p] = s.rows[p].ap != 0.0 ? b[p] - t[p] : 0.0;
  r0 = r;
  const double bnorm = std::sqrt(dot_active(s, b, b));
  SolveReport rep;
  if (bnorm == 0.0) {
    rep.converged = true;
    return rep;
  }
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  auto precondition = [&](const std::vector<double>& in, std::vector<double>& out) {
    for (std::size_t p = 0; p < n; ++p) out[p] = s.rows[p].ap != 0.0 ? in[p] / s.rows[p].ap : 0.0;
    fill_periodic(l, periodic, out);
  };
  for (int it = 0; it < max_iterations; ++it) {
    const double rho_new = dot_active(s, r0, r);
    if (rho_new == 0.0) break;
    const double beta = (rho_new / rho) * (alpha / omega);
    rho = rho_new;
    for (std::size_t p = 0; p < n; ++p) pv[p] = r[p] + beta * (pv[p] - omega * v[p]);
    precondition(pv, ph);
    apply(s, ph, v);
    alpha = rho / dot_active(s, r0, v);
    for (std::size_t p = 0; p < n; ++p) sv[p] = r[p] - alpha * v[p];
    precondition(sv, sh);
    apply(s, sh, t);
    const double tt = dot_active(s, t, t);
    omega = tt > 0.0 ? dot_active(s, t, sv) / tt : 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      if (s.rows[p].ap == 0.0) continue;
      x[p] += alpha * ph[p] + omega * sh[p];
      r[p] = sv[p] - omega * t[p];
    }
    rep.iterations = it + 1;
    rep.residual = std::sqrt(dot_active(s, r, r)) / bnorm;
    if (rep.residual <= tolerance) {
      rep.converged = true;
      break;
    }
    if (omega == 0.0) break;
  }
  fill_periodic(l, periodic, x);
  return rep;
}

}  // namespace kiln::fluid
