#pragma once
// Classic test functions and run helpers for the CMA-ES tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/QR>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/optim/cmaes.hpp>

namespace toorad::test {

struct Sphere {
  template <class V>
  double operator()(const V& x) const {
    return x.squaredNorm();
  }
};

/// Ellipsoid with condition number `cond`: Σ cond^(i/(n−1)) x_i².
struct Ellipsoid {
  double cond = 1e6;
  template <class V>
  double operator()(const V& x) const {
    const auto n = x.size();
    double s = 0;
    for (Eigen::Index i = 0; i < n; ++i) s += std::pow(cond, n > 1 ? double(i) / double(n - 1) : 0.0) * x[i] * x[i];
    return s;
  }
};

struct Cigar {
  template <class V>
  double operator()(const V& x) const {
    return x[0] * x[0] + 1e6 * (x.squaredNorm() - x[0] * x[0]);
  }
};

struct Tablet {
  template <class V>
  double operator()(const V& x) const {
    return 1e6 * x[0] * x[0] + (x.squaredNorm() - x[0] * x[0]);
  }
};

struct Rosenbrock {
  template <class V>
  double operator()(const V& x) const {
    double s = 0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
      s += 100 * (x[i] * x[i] - x[i + 1]) * (x[i] * x[i] - x[i + 1]) + (x[i] - 1) * (x[i] - 1);
    return s;
  }
};

struct Rastrigin {
  template <class V>
  double operator()(const V& x) const {
    double s = 10.0 * double(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) s += x[i] * x[i] - 10 * std::cos(2 * toorad::kPi * x[i]);
    return s;
  }
};

/// A fixed random orthogonal matrix (QR of a seeded Gaussian matrix).
template <int N>
Eigen::Matrix<double, N, N> random_rotation(std::uint64_t seed) {
  Rng rng(seed);
  Eigen::Matrix<double, N, N> G;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) G(i, j) = rng.normal();
  return Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(G).householderQ();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Options with pycma's defaults plus a target, as in the reference measurements.
inline CmaesOptions<double> target_options(double sigma0, double f_target, std::uint64_t seed) {
  CmaesOptions<double> o;
  o.sigma0 = sigma0;
  o.f_target = f_target;
  o.seed = seed;
  return o;
}

/// Options with every tolerance criterion off (runs until max_iterations).
inline CmaesOptions<double> no_tolerance_options(double sigma0, std::uint64_t seed, int max_iterations) {
  CmaesOptions<double> o;
  o.sigma0 = sigma0;
  o.seed = seed;
  o.max_iterations = max_iterations;
  o.tol_fun = o.tol_hist_fun = o.tol_x = o.tol_condition = o.tol_up_sigma = o.tol_fac_up_x = 0;
  o.tol_stagnation = -1;
  o.tol_flat_fitness = -1;
  o.tol_no_effect = false;
  return o;
}

/// Evaluations of each successful run (f ≤ 1e-8 from x0 = 3·1) over `seeds` seeds.
template <int N, class F>
std::vector<double> evaluations_to_target(const F& f, int seeds, double sigma0 = 0.5, int* successes = nullptr,
                                          bool active = true) {
  std::vector<double> evaluations;
  for (int seed = 1; seed <= seeds; ++seed) {
    CmaesOptions<double> o = target_options(sigma0, 1e-8, std::uint64_t(seed));
    o.active = active;
    const auto r = cmaes_minimize(f, Vec<double, N>::Constant(3.0).eval(), o);
    if (r.status == CmaesStatus::FTarget) evaluations.push_back(double(r.evaluations));
  }
  if (successes) *successes = int(evaluations.size());
  return evaluations;
}

}  // namespace toorad::test
