#include "linear_solvers/multigrid.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "grid/ghosts.hpp"

namespace kiln::fluid {

namespace {

struct Level {
  Layout lay;
  std::array<int, 3> factor{1, 1, 1};  // coarsening factor towards the next level
  std::array<std::vector<double>, 3> K;
  std::vector<double> diag, x, b, r;
};

inline double neighbour_sum(const Level& L, const double* x, std::size_t p) {
  const auto sx = static_cast<std::size_t>(L.lay.stride[0]);
  const auto sy = static_cast<std::size_t>(L.lay.stride[1]);
  const auto sz = static_cast<std::size_t>(L.lay.stride[2]);
  return L.K[0][p] * x[p - sx] + L.K[0][p + sx] * x[p + sx] + L.K[1][p] * x[p - sy] +
         L.K[1][p + sy] * x[p + sy] + L.K[2][p] * x[p - sz] + L.K[2][p + sz] * x[p + sz];
}

}  // namespace

struct PressureSolver::Impl {
  std::array<bool, 3> periodic{};
  MultigridSettings settings;
  std::vector<Level> levels;
  bool singular = true;
  // coarsest-level direct solver
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  std::vector<std::ptrdiff_t> coarse_cells;  // padded index of each unknown
  std::array<std::vector<double>, 3> factored_K;
  bool factored = false;
  std::vector<double> pcg_r, pcg_z, pcg_p, pcg_q, pcg_b;

  void fill(const Level& L, std::vector<double>& v) const { fill_periodic(L.lay, periodic, v); }

  void compute_diag(Level& L) const {
    const auto& l = L.lay;
    for (int d = 0; d < 3; ++d)
      if (periodic[d] && l.n[d] == 1) std::fill(L.K[d].begin(), L.K[d].end(), 0.0);
    for (auto& Kd : L.K) fill(L, Kd);
    std::fill(L.diag.begin(), L.diag.end(), 0.0);
    for_each_row(l, [&](int, int, std::size_t p0) {
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t p = p0 + static_cast<std::size_t>(i);
        double s = 0.0;
        for (int d = 0; d < 3; ++d) s += L.K[d][p] + L.K[d][p + static_cast<std::size_t>(l.stride[d])];
        L.diag[p] = s;
      }
    });
  }

  void smooth(Level& L, int sweeps, bool reverse) const {
    const auto& l = L.lay;
    for (int s = 0; s < sweeps; ++s)
      for (int c = 0; c < 2; ++c) {
        const int colour = reverse ? 1 - c : c;
        for_each_row(l, [&](int j, int k, std::size_t p0) {
          for (int i = (j + k + colour) & 1; i < l.n[0]; i += 2) {
            const std::size_t p = p0 + static_cast<std::size_t>(i);
            if (L.diag[p] > 0.0) L.x[p] = (L.b[p] + neighbour_sum(L, L.x.data(), p)) / L.diag[p];
          }
        });
        fill(L, L.x);
      }
  }

  void residual(Level& L) const {
    const auto& l = L.lay;
    for_each_row(l, [&](int, int, std::size_t p0) {
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t p = p0 + static_cast<std::size_t>(i);
        L.r[p] = L.diag[p] > 0.0 ? L.b[p] - (L.diag[p] * L.x[p] - neighbour_sum(L, L.x.data(), p)) : 0.0;
      }
    });
  }

  void build_levels(const Layout& fine) {
    Level& f = levels.front();
    compute_diag(f);
    levels.resize(1);
    while (true) {
      Level& L = levels.back();
      std::array<int, 3> nc = L.lay.n;
      std::array<int, 3> factor{1, 1, 1};
      const std::size_t cells = L.lay.cells();
      if (static_cast<int>(cells) <= settings.coarsest_cells) break;
      for (int d = 0; d < 3; ++d)
        if (L.lay.n[d] % 2 == 0 && L.lay.n[d] >= 2) {
          factor[d] = 2;
          nc[d] = L.lay.n[d] / 2;
        }
      if (factor == std::array<int, 3>{1, 1, 1}) break;
      L.factor = factor;
      Level C;
      C.lay = Layout::make(nc, 1);
      for (auto& Kd : C.K) Kd.assign(C.lay.size, 0.0);
      C.diag.assign(C.lay.size, 0.0);
      C.x.assign(C.lay.size, 0.0);
      C.b.assign(C.lay.size, 0.0);
      C.r.assign(C.lay.size, 0.0);
      levels.push_back(std::move(C));
    }
    (void)fine;
  }

  void coarsen_coefficients() {
    for (std::size_t lv = 0; lv + 1 < levels.size(); ++lv) {
      const Level& F = levels[lv];
      Level& C = levels[lv + 1];
      const auto& fr = F.factor;
      for (int d = 0; d < 3; ++d) {
        std::array<int, 3> hi = C.lay.n;
        hi[d] += 1;  // faces 0..n[d] along d
        for (int k = 0; k < hi[2]; ++k)
          for (int j = 0; j < hi[1]; ++j)
            for (int i = 0; i < hi[0]; ++i) {
              const std::array<int, 3> cc{i, j, k};
              double sum = 0.0;
              std::array<int, 3> span = fr;
              span[d] = 1;
              for (int c = 0; c < span[2]; ++c)
                for (int b = 0; b < span[1]; ++b)
                  for (int a = 0; a < span[0]; ++a) {
                    const std::array<int, 3> off{a, b, c};
                    std::array<int, 3> fi{};
                    for (int e = 0; e < 3; ++e) fi[e] = cc[e] * fr[e] + off[e];
                    sum += F.K[d][static_cast<std::size_t>(F.lay.at(fi[0], fi[1], fi[2]))];
                  }
              C.K[d][static_cast<std::size_t>(C.lay.at(i, j, k))] = sum / fr[d];
            }
      }
      compute_diag(C);
    }
  }

  void restrict_residual(const Level& F, Level& C) const {
    const auto& fr = F.factor;
    const auto& cl = C.lay;
    for_each_row(cl, [&](int j, int k, std::size_t p0) {
      for (int i = 0; i < cl.n[0]; ++i) {
        double sum = 0.0;
        for (int c = 0; c < fr[2]; ++c)
          for (int b = 0; b < fr[1]; ++b)
            for (int a = 0; a < fr[0]; ++a)
              sum += F.r[static_cast<std::size_t>(F.lay.at(i * fr[0] + a, j * fr[1] + b, k * fr[2] + c))];
        C.b[p0 + static_cast<std::size_t>(i)] = sum;
        C.x[p0 + static_cast<std::size_t>(i)] = 0.0;
      }
    });
  }

  void prolong_add(Level& F, const Level& C) const {
    const auto& fr = F.factor;
    const auto& fl = F.lay;
    for_each_row(fl, [&](int j, int k, std::size_t p0) {
      const double* xc = C.x.data() + C.lay.at(0, j / fr[1], k / fr[2]);
      double* xf = F.x.data() + p0;
      const double* diag = F.diag.data() + p0;
      if (fr[0] == 2) {
        for (int i = 0; i < fl.n[0]; ++i) xf[i] += diag[i] > 0.0 ? xc[i >> 1] : 0.0;
      } else {
        for (int i = 0; i < fl.n[0]; ++i) xf[i] += diag[i] > 0.0 ? xc[i] : 0.0;
      }
    });
    fill(F, F.x);
  }

  void factor_coarsest() {
    Level& L = levels.back();
    bool same = factored;
    for (int d = 0; d < 3 && same; ++d) same = factored_K[d] == L.K[d];
    if (same) return;
    const auto& l = L.lay;
    std::vector<int> id(l.size, -1);
    coarse_cells.clear();
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      if (L.diag[static_cast<std::size_t>(p)] > 0.0) {
        id[static_cast<std::size_t>(p)] = static_cast<int>(coarse_cells.size());
        coarse_cells.push_back(p);
      }
    });
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t r = 0; r < coarse_cells.size(); ++r) {
      const auto p = static_cast<std::size_t>(coarse_cells[r]);
      double diag = L.diag[p];
      if (singular && r == 0) diag *= 2.0;  // pins the constant mode; fine for a preconditioner
      t.emplace_back(static_cast<int>(r), static_cast<int>(r), diag);
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
          const std::ptrdiff_t q = side == 0 ? static_cast<std::ptrdiff_t>(p) - l.stride[d] : static_cast<std::ptrdiff_t>(p) + l.stride[d];
          const double Kf = side == 0 ? L.K[d][p] : L.K[d][static_cast<std::size_t>(q)];
          if (Kf == 0.0) continue;
          // map ghosts of periodic directions to their image
          std::array<int, 3> c{};
          std::ptrdiff_t rem = q;
          for (int e = 2; e >= 0; --e) {
            c[e] = static_cast<int>(rem / l.stride[e]) - l.ghost;
            rem %= l.stride[e];
          }
          bool outside = false;
          for (int e = 0; e < 3; ++e) {
            if (c[e] >= 0 && c[e] < l.n[e]) continue;
            if (periodic[e]) c[e] = (c[e] + l.n[e]) % l.n[e];
            else outside = true;
          }
          if (outside) continue;  // Dirichlet ghost (value 0)
          const int col = id[static_cast<std::size_t>(l.at(c[0], c[1], c[2]))];
          if (col >= 0) t.emplace_back(static_cast<int>(r), col, -Kf);
        }
    }
    Eigen::SparseMatrix<double> A(static_cast<int>(coarse_cells.size()), static_cast<int>(coarse_cells.size()));
    A.setFromTriplets(t.begin(), t.end());
    ldlt.compute(A);
    factored_K = L.K;
    factored = true;
  }

  void solve_coarsest(Level& L) {
    Eigen::VectorXd rhs(static_cast<int>(coarse_cells.size()));
    double mean = 0.0;
    for (std::size_t r = 0; r < coarse_cells.size(); ++r) {
      rhs[static_cast<int>(r)] = L.b[static_cast<std::size_t>(coarse_cells[r])];
      mean += rhs[static_cast<int>(r)];
    }
    if (singular && !coarse_cells.empty()) rhs.array() -= mean / static_cast<double>(coarse_cells.size());
    const Eigen::VectorXd sol = ldlt.solve(rhs);
    for (std::size_t r = 0; r < coarse_cells.size(); ++r) L.x[static_cast<std::size_t>(coarse_cells[r])] = sol[static_cast<int>(r)];
    fill(L, L.x);
  }

  void vcycle(std::size_t lv) {
    Level& L = levels[lv];
    if (lv + 1 == levels.size()) {
      solve_coarsest(L);
      return;
    }
    {
      const auto planes = active_planes(L.lay);
      std::fill(L.x.begin() + static_cast<std::ptrdiff_t>(planes.begin), L.x.begin() + static_cast<std::ptrdiff_t>(planes.end), 0.0);
    }
    smooth(L, settings.pre_smooth, false);
    residual(L);
    restrict_residual(L, levels[lv + 1]);
    vcycle(lv + 1);
    prolong_add(L, levels[lv + 1]);
    smooth(L, settings.post_smooth, true);
  }

  double dot(const Level& L, const std::vector<double>& a, const std::vector<double>& b) const {
    const auto& l = L.lay;
    double s = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : s) schedule(static) if (worth_threads(l))
    for (int k = 0; k < l.n[2]; ++k)
      for (int j = 0; j < l.n[1]; ++j) {
        const auto p0 = static_cast<std::size_t>(l.at(0, j, k));
        for (int i = 0; i < l.n[0]; ++i) s += a[p0 + static_cast<std::size_t>(i)] * b[p0 + static_cast<std::size_t>(i)];
      }
    return s;
  }

  void remove_mean(const Level& L, std::vector<double>& v) const {
    const auto& l = L.lay;
    double sum = 0.0;
    std::size_t count = 0;
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      if (L.diag[static_cast<std::size_t>(p)] > 0.0) {
        sum += v[static_cast<std::size_t>(p)];
        ++count;
      }
    });
    if (count == 0) return;
    const double mean = sum / static_cast<double>(count);
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      auto& x = v[static_cast<std::size_t>(p)];
      x = L.diag[static_cast<std::size_t>(p)] > 0.0 ? x - mean : 0.0;
    });
  }

  void apply_fine(std::vector<double>& x, std::vector<double>& y) const {
    const Level& L = levels.front();
    fill(L, x);
    const auto& l = L.lay;
    for_each_row(l, [&](int, int, std::size_t p0) {
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t p = p0 + static_cast<std::size_t>(i);
        y[p] = L.diag[p] > 0.0 ? L.diag[p] * x[p] - neighbour_sum(L, x.data(), p) : 0.0;
      }
    });
  }
};

PressureSolver::PressureSolver(const Layout& layout, std::array<bool, 3> periodic, MultigridSettings settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->periodic = periodic;
  impl_->settings = settings;
  Level f;
  f.lay = layout;
  for (auto& Kd : f.K) Kd.assign(layout.size, 0.0);
  f.diag.assign(layout.size, 0.0);
  f.x.assign(layout.size, 0.0);
  f.b.assign(layout.size, 0.0);
  f.r.assign(layout.size, 0.0);
  impl_->levels.push_back(std::move(f));
  for (auto* v : {&impl_->pcg_r, &impl_->pcg_z, &impl_->pcg_p, &impl_->pcg_q}) v->assign(layout.size, 0.0);
}

PressureSolver::~PressureSolver() = default;
PressureSolver::PressureSolver(PressureSolver&&) noexcept = default;
PressureSolver& PressureSolver::operator=(PressureSolver&&) noexcept = default;

std::array<std::vector<double>, 3>& PressureSolver::coefficients() { return impl_->levels.front().K; }
const Layout& PressureSolver::layout() const { return impl_->levels.front().lay; }
bool PressureSolver::singular() const { return impl_->singular; }
int PressureSolver::levels() const { return static_cast<int>(impl_->levels.size()); }

void PressureSolver::commit() {
  auto& I = *impl_;
  if (I.levels.size() == 1) I.build_levels(I.levels.front().lay);
  I.compute_diag(I.levels.front());
  // Dirichlet faces: a boundary face with K > 0 on a non-periodic side
  const Level& f = I.levels.front();
  const auto& l = f.lay;
  bool dirichlet = false;
  for (int d = 0; d < 3 && !dirichlet; ++d) {
    if (I.periodic[d]) continue;
    std::array<int, 3> c{};
    const int e1 = (d + 1) % 3;
    const int e2 = (d + 2) % 3;
    for (c[e2] = 0; c[e2] < l.n[e2] && !dirichlet; ++c[e2])
      for (c[e1] = 0; c[e1] < l.n[e1] && !dirichlet; ++c[e1]) {
        c[d] = 0;
        if (f.K[d][static_cast<std::size_t>(l.at(c[0], c[1], c[2]))] > 0.0) dirichlet = true;
        c[d] = l.n[d];
        if (f.K[d][static_cast<std::size_t>(l.at(c[0], c[1], c[2]))] > 0.0) dirichlet = true;
      }
  }
  I.singular = !dirichlet;
  I.coarsen_coefficients();
  I.factor_coarsest();
}

void PressureSolver::apply(std::vector<double>& x, std::vector<double>& y) const { impl_->apply_fine(x, y); }

SolveReport PressureSolver::solve(const std::vector<double>& b_in, std::vector<double>& x) {
  auto& I = *impl_;
  Level& F = I.levels.front();
  auto& r = I.pcg_r;
  auto& z = I.pcg_z;
  auto& p = I.pcg_p;
  auto& q = I.pcg_q;
  std::vector<double>& b = I.pcg_b;
  b.assign(b_in.begin(), b_in.end());
  if (I.singular) I.remove_mean(F, b);
  I.apply_fine(x, q);
  const auto planes = active_planes(F.lay);
  for (std::size_t i = planes.begin; i < planes.end; ++i) r[i] = F.diag[i] > 0.0 ? b[i] - q[i] : 0.0;
  const double bnorm = std::sqrt(I.dot(F, b, b));
  SolveReport rep;
  auto done = [&](double rr) {
    rep.residual = bnorm > 0.0 ? std::sqrt(rr) / bnorm : 0.0;
    if (std::sqrt(rr) <= I.settings.relative_tolerance * bnorm) return true;
    if (I.settings.absolute_tolerance <= 0.0) return false;
    double rmax = 0.0;
    for_each_cell(F.lay, [&](int, int, int, std::ptrdiff_t c) { rmax = std::max(rmax, std::abs(r[static_cast<std::size_t>(c)])); });
    return rmax <= I.settings.absolute_tolerance;
  };
  double rr = I.dot(F, r, r);
  if (done(rr)) {
    rep.converged = true;
    return rep;
  }
  auto precondition = [&]() {
    std::copy(r.begin() + static_cast<std::ptrdiff_t>(planes.begin), r.begin() + static_cast<std::ptrdiff_t>(planes.end),
              F.b.begin() + static_cast<std::ptrdiff_t>(planes.begin));
    I.vcycle(0);
    std::copy(F.x.begin() + static_cast<std::ptrdiff_t>(planes.begin), F.x.begin() + static_cast<std::ptrdiff_t>(planes.end),
              z.begin() + static_cast<std::ptrdiff_t>(planes.begin));
    if (I.singular) I.remove_mean(F, z);
  };
  precondition();
  std::copy(z.begin() + static_cast<std::ptrdiff_t>(planes.begin), z.begin() + static_cast<std::ptrdiff_t>(planes.end),
            p.begin() + static_cast<std::ptrdiff_t>(planes.begin));
  double rz = I.dot(F, r, z);
  for (int it = 0; it < I.settings.max_iterations; ++it) {
    I.apply_fine(p, q);
    const double pq = I.dot(F, p, q);
    if (pq <= 0.0) break;
    const double alpha = rz / pq;
    const auto i0 = static_cast<std::ptrdiff_t>(planes.begin);
    const auto n = static_cast<std::ptrdiff_t>(planes.end);
#pragma omp parallel for schedule(static) if (n - i0 >= 8192)
    for (std::ptrdiff_t i = i0; i < n; ++i) {
      x[static_cast<std::size_t>(i)] += alpha * p[static_cast<std::size_t>(i)];
      r[static_cast<std::size_t>(i)] -= alpha * q[static_cast<std::size_t>(i)];
    }
    rr = I.dot(F, r, r);
    rep.iterations = it + 1;
    if (done(rr)) {
      rep.converged = true;
      break;
    }
    precondition();
    const double rz_new = I.dot(F, r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (n - i0 >= 8192)
    for (std::ptrdiff_t i = i0; i < n; ++i) p[static_cast<std::size_t>(i)] = z[static_cast<std::size_t>(i)] + beta * p[static_cast<std::size_t>(i)];
  }
  if (I.singular) I.remove_mean(F, x);
  fill_periodic(F.lay, I.periodic, x);
  return rep;
}

}  // namespace kiln::fluid
