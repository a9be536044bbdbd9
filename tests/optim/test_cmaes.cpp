// CMA-ES behaviour against pycma 4.4's figures (docs/validation.md, "CMA-ES"). Every
// statistical test uses fixed seeds, so it is deterministic; thresholds allow for the spread of the
// reference distributions, not for flakiness.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/optim/cmaes.hpp>

#include "optim/cmaes_test_functions.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using namespace toorad::test;

TEST_CASE("optim: sphere needs as many evaluations as pycma", "[optim][cmaes]") {
  // pycma median 576 (n = 4, 51 seeds), 1499 (n = 10).
  const double m4 = median(evaluations_to_target<4>(Sphere{}, 51));
  CHECK(m4 >= 540);
  CHECK(m4 <= 630);
  const double m10 = median(evaluations_to_target<10>(Sphere{}, 21));
  CHECK(m10 >= 1420);
  CHECK(m10 <= 1600);
}

TEST_CASE("optim: ill-conditioned functions within 15 % of pycma's evaluations", "[optim][cmaes]") {
  struct Case {
    const char* name;
    double pycma;
    double ours;
  };
  const Case cases[] = {
      {"elli n=4", 1118, median(evaluations_to_target<4>(Ellipsoid{}, 51))},
      {"cigar n=4", 1275, median(evaluations_to_target<4>(Cigar{}, 51))},
      {"tablet n=4", 1023, median(evaluations_to_target<4>(Tablet{}, 51))},
      {"elli n=10", 4138, median(evaluations_to_target<10>(Ellipsoid{}, 21))},
      {"tablet n=10", 3105, median(evaluations_to_target<10>(Tablet{}, 21))},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name, c.ours);
    CHECK(c.ours == Approx(c.pycma).epsilon(0.15));
  }
}

TEST_CASE("optim: the active update clearly beats the non-active one on the ellipsoid", "[optim][cmaes]") {
  int ok_active = 0, ok_passive = 0;
  const double active = median(evaluations_to_target<4>(Ellipsoid{}, 21, 0.5, &ok_active, true));
  const double passive = median(evaluations_to_target<4>(Ellipsoid{}, 21, 0.5, &ok_passive, false));
  REQUIRE(ok_active == 21);
  REQUIRE(ok_passive == 21);
  // libcmaes' non-active CMA-ES needs ≈ 1640 where pycma's active one needs ≈ 1118.
  CHECK(passive > 1.25 * active);
  CHECK(passive == Approx(1640).epsilon(0.2));
}

TEST_CASE("optim: linear convergence rate on the sphere", "[optim][cmaes]") {
  // Evaluations per decade of f while 1e-2 > f > 1e-8, least squares over iteration bests.
  auto rate = [](auto x0, int seed) {
    using V = decltype(x0);
    Cmaes<double, V::RowsAtCompileTime> es(x0, target_options(0.5, 1e-9, std::uint64_t(seed)));
    std::vector<double> evals, logs;
    while (es.status() == CmaesStatus::Running) {
      const auto& X = es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = X.col(k).squaredNorm();
      es.tell(es.fitness());
      const double f = es.best_f();
      if (f < 1e-2 && f > 1e-8) {
        evals.push_back(double(es.evaluations()));
        logs.push_back(std::log10(f));
      }
    }
    double me = 0, ml = 0;
    for (std::size_t i = 0; i < evals.size(); ++i) me += evals[i], ml += logs[i];
    me /= double(evals.size());
    ml /= double(evals.size());
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < evals.size(); ++i) {
      sxy += (evals[i] - me) * (logs[i] - ml);
      sxx += (evals[i] - me) * (evals[i] - me);
    }
    return -sxx / sxy;  // evaluations per decade
  };
  std::vector<double> r4, r10;
  for (int seed = 1; seed <= 11; ++seed) {
    r4.push_back(rate(Vec<double, 4>::Constant(3.0).eval(), seed));
    r10.push_back(rate(Vec<double, 10>::Constant(3.0).eval(), seed));
  }
  CHECK(median(r4) == Approx(63).margin(5));     // pycma 63 [61–66]
  CHECK(median(r10) == Approx(151).margin(10));  // pycma 151 [146–159]
}

TEST_CASE("optim: learns the ellipsoid's shape and keeps C positive definite", "[optim][cmaes]") {
  std::vector<double> axis_ratios;
  for (int seed = 1; seed <= 11; ++seed) {
    Cmaes<double, 4> es(Vec<double, 4>::Constant(3.0), target_options(0.5, 1e-8, std::uint64_t(seed)));
    const Ellipsoid elli{1e6};
    double min_axis = std::numeric_limits<double>::infinity();
    while (es.status() == CmaesStatus::Running) {
      const auto& X = es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = elli(X.col(k));
      es.tell(es.fitness());
      min_axis = std::min(min_axis, es.axis_lengths().minCoeff());
      // C symmetric positive definite at every iteration
      const Eigen::Matrix4d C = es.covariance();
      REQUIRE((C - C.transpose()).cwiseAbs().maxCoeff() == 0.0);
      REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(C).eigenvalues().minCoeff() > 0);
    }
    REQUIRE(es.status() == CmaesStatus::FTarget);
    REQUIRE(min_axis > 0);
    axis_ratios.push_back(es.axis_lengths().maxCoeff() / es.axis_lengths().minCoeff());
  }
  // ideal √cond = 1000; pycma median 994 (833–1556)
  CHECK(median(axis_ratios) >= 500);
  CHECK(median(axis_ratios) <= 2000);
}

TEST_CASE("optim: exactly invariant to strictly increasing transformations of f", "[optim][cmaes]") {
  const Ellipsoid elli{1e6};
  const auto options = no_tolerance_options(0.5, 7, 200);
  Cmaes<double, 4> a(Vec<double, 4>::Constant(3.0), options), b(Vec<double, 4>::Constant(3.0), options);
  for (int it = 0; it < 200; ++it) {
    const auto& Xa = a.ask();
    const auto& Xb = b.ask();
    for (int k = 0; k < a.lambda(); ++k) {
      a.fitness()[k] = elli(Xa.col(k));
      b.fitness()[k] = 7 * std::pow(elli(Xb.col(k)), 0.25) + 3;
    }
    a.tell(a.fitness());
    b.tell(b.fitness());
    REQUIRE(a.user_mean() == b.user_mean());  // bit-identical, as pycma
    REQUIRE(a.sigma() == b.sigma());
  }
}

TEST_CASE("optim: translation invariance", "[optim][cmaes]") {
  const Vec<double, 4> shift(1.5, -2.0, 0.25, 3.0);
  const auto options = no_tolerance_options(0.5, 3, 60);
  Cmaes<double, 4> a(Vec<double, 4>::Constant(3.0), options);
  Cmaes<double, 4> b(Vec<double, 4>::Constant(3.0) + shift, options);
  for (int it = 0; it < 60; ++it) {
    const auto& Xa = a.ask();
    const auto& Xb = b.ask();
    for (int k = 0; k < a.lambda(); ++k) {
      a.fitness()[k] = Rosenbrock{}(Xa.col(k));
      b.fitness()[k] = Rosenbrock{}((Xb.col(k) - shift).eval());
    }
    a.tell(a.fitness());
    b.tell(b.fitness());
  }
  REQUIRE((b.user_mean() - shift - a.user_mean()).cwiseAbs().maxCoeff() < 1e-12);
  REQUIRE(b.sigma() == Approx(a.sigma()).epsilon(1e-12));
}

TEST_CASE("optim: rotation invariance in distribution", "[optim][cmaes]") {
  const Eigen::Matrix4d R = random_rotation<4>(77);
  const Ellipsoid elli{1e6};
  auto rotated = [&](const Vec<double, 4>& x) { return elli((R * x).eval()); };
  const double plain = median(evaluations_to_target<4>(elli, 31));
  const double rot = median(evaluations_to_target<4>(rotated, 31));
  CHECK(rot == Approx(plain).epsilon(0.1));  // pycma 1118 vs 1123
}

TEST_CASE("optim: step size grows on a linear function", "[optim][cmaes]") {
  std::vector<double> slopes;
  for (int seed = 1; seed <= 11; ++seed) {
    Cmaes<double, 4> es(Vec<double, 4>::Zero(), no_tolerance_options(1.0, std::uint64_t(seed), 100));
    while (es.status() == CmaesStatus::Running) {
      const auto& X = es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = X(0, k);
      es.tell(es.fitness());
    }
    REQUIRE(es.sigma() > 1e5);
    slopes.push_back(std::log10(es.sigma()) / 100);
  }
  // On a linear function the selected z = C^{-1/2} y do not depend on C, so the stationary
  // ‖p_σ‖ follows from the constants alone: with n = 4, λ = 8, pycma's c_σ, d_σ and weights and the
  // expected order statistics of 8 normals, ‖p_σ‖ ≈ 3.5 and Δ log10 σ ≈ 0.12 per iteration. (The
  // figure quoted for pycma is 0.078; see docs/optim.md, "Deviations from pycma".)
  CHECK(median(slopes) == Approx(0.12).margin(0.015));
}

TEST_CASE("optim: no step-size drift under random selection", "[optim][cmaes]") {
  std::vector<double> drifts;
  for (int seed = 1; seed <= 11; ++seed) {
    Cmaes<double, 4> es(Vec<double, 4>::Zero(), no_tolerance_options(1.0, std::uint64_t(seed), 1000));
    Rng noise(1000 + std::uint64_t(seed));
    while (es.status() == CmaesStatus::Running) {
      es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = noise.uniform();
      es.tell(es.fitness());
    }
    drifts.push_back(std::log10(es.sigma()) / 1000);
  }
  CHECK(std::abs(median(drifts)) < 0.002);  // pycma +0.0004
}

TEST_CASE("optim: Rosenbrock is solved in most runs with pycma-like effort", "[optim][cmaes]") {
  int successes = 0;
  const auto evaluations = evaluations_to_target<4>(Rosenbrock{}, 51, 0.5, &successes);
  CHECK(successes >= 44);  // ≥ 85 % (pycma 49/51; the rest end near the local optimum)
  CHECK(median(evaluations) == Approx(1180).epsilon(0.15));
}

TEST_CASE("optim: IPOP and BIPOP restarts solve Rastrigin", "[optim][cmaes]") {
  for (CmaesRestarts strategy : {CmaesRestarts::Ipop, CmaesRestarts::Bipop}) {
    std::vector<double> evaluations;
    int successes = 0;
    for (int seed = 1; seed <= 11; ++seed) {
      Rng start(500 + std::uint64_t(seed));
      Vec<double, 4> x0;
      for (int i = 0; i < 4; ++i) x0[i] = start.uniform(-5, 5);
      CmaesOptions<double> o = target_options(2.0, 1e-8, std::uint64_t(seed));
      o.restarts = strategy;
      o.max_restarts = strategy == CmaesRestarts::Bipop ? 30 : 9;  // BIPOP's small runs count as restarts
      const auto r = cmaes_minimize(Rastrigin{}, x0, o);
      if (r.status == CmaesStatus::FTarget) {
        ++successes;
        evaluations.push_back(double(r.evaluations));
      }
    }
    CAPTURE(int(strategy), median(evaluations));
    CHECK(successes == 11);
    CHECK(median(evaluations) < 40000);  // pycma IPOP median ≈ 12k
  }
}

TEST_CASE("optim: restarts stop at f_target and respect the global budget", "[optim][cmaes]") {
  CmaesOptions<double> o = target_options(2.0, 1e-8, 4);
  o.restarts = CmaesRestarts::Ipop;
  int calls = 0;
  double best_seen = std::numeric_limits<double>::infinity();
  std::int64_t calls_at_hit = -1;
  auto counted = [&](const Vec<double, 4>& x) {
    const double f = Rastrigin{}(x);
    ++calls;
    best_seen = std::min(best_seen, f);
    if (best_seen <= 1e-8 && calls_at_hit < 0) calls_at_hit = calls;
    return f;
  };
  const auto r = cmaes_minimize(counted, Vec<double, 4>::Constant(3.0).eval(), o);
  REQUIRE(r.status == CmaesStatus::FTarget);
  REQUIRE(r.evaluations == calls);
  REQUIRE(calls_at_hit > 0);
  // Only the rest of the population in which the target was hit was evaluated after it.
  REQUIRE(calls - calls_at_hit < (8 << r.restarts));  // λ of the last run
  REQUIRE(calls % 8 == 0);

  for (CmaesRestarts strategy : {CmaesRestarts::Ipop, CmaesRestarts::Bipop}) {
    CmaesOptions<double> budget = target_options(2.0, -1.0, 5);  // unreachable target
    budget.restarts = strategy;
    budget.max_restarts = 50;
    budget.max_evaluations = 5000;
    const auto b = cmaes_minimize(Rastrigin{}, Vec<double, 4>::Constant(3.0).eval(), budget);
    CAPTURE(int(strategy));
    REQUIRE(b.evaluations >= 5000);
    REQUIRE(b.evaluations < 5000 + 8 * 64);  // at most one population beyond the budget
    REQUIRE(b.status == CmaesStatus::MaxEvaluations);
    REQUIRE(b.restarts >= 2);
  }
}

TEST_CASE("optim: termination criteria stop runs and report their names", "[optim][cmaes]") {
  SECTION("sphere without a target stops by a tolerance long before max_iterations") {
    CmaesOptions<double> o;
    o.sigma0 = 0.5;
    Cmaes<double, 4> es(Vec<double, 4>::Constant(3.0), o);
    while (es.status() == CmaesStatus::Running) {
      const auto& X = es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = X.col(k).squaredNorm();
      es.tell(es.fitness());
    }
    const std::set<CmaesStatus> tolerances{CmaesStatus::TolFun, CmaesStatus::TolHistFun, CmaesStatus::TolX};
    REQUIRE(tolerances.count(es.status()) == 1);
    REQUIRE(es.iteration() < es.max_iterations() / 3);
    REQUIRE(es.best_f() < 1e-12);
  }
  SECTION("a flat function stops by flat fitness within a few iterations") {
    const auto r = cmaes_minimize([](const Vec<double, 3>&) { return 1.0; }, Vec<double, 3>::Zero().eval(),
                                  CmaesOptions<double>{});
    REQUIRE(r.status == CmaesStatus::FlatFitness);
    REQUIRE(r.iterations <= 3);
  }
  SECTION("max_iterations, max_evaluations and f_target") {
    CmaesOptions<double> o;
    o.max_iterations = 17;
    auto r = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o);
    REQUIRE(r.status == CmaesStatus::MaxIterations);
    REQUIRE(r.iterations == 17);
    o.max_iterations = 0;
    o.max_evaluations = 100;
    r = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o);
    REQUIRE(r.status == CmaesStatus::MaxEvaluations);
    REQUIRE(r.evaluations == 104);  // whole populations of 8
    o.max_evaluations = std::numeric_limits<std::int64_t>::max();
    o.f_target = 0.5;
    r = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o);
    REQUIRE(r.status == CmaesStatus::FTarget);
    REQUIRE(r.f <= 0.5);
  }
  SECTION("default max_iterations is pycma's 100 + 150 (n+3)^2 / sqrt(lambda)") {
    Cmaes<double, 4> es(Vec<double, 4>::Zero(), CmaesOptions<double>{});
    REQUIRE(es.max_iterations() == int(100 + 150 * 49 / std::sqrt(8.0)));
  }
  SECTION("a tiny initial step size is flagged by tolfacupx, and converges without it") {
    CmaesOptions<double> o = target_options(1e-6, 1e-8, 2);
    REQUIRE(cmaes_minimize(Sphere{}, Vec<double, 4>::Constant(3.0).eval(), o).status == CmaesStatus::TolFacUpX);
    o.tol_fac_up_x = 0;
    REQUIRE(cmaes_minimize(Sphere{}, Vec<double, 4>::Constant(3.0).eval(), o).status == CmaesStatus::FTarget);
  }
  SECTION("divergence on a linear function is caught by tolfacupx") {
    CmaesOptions<double> o;
    o.sigma0 = 1;
    const auto r = cmaes_minimize([](const Vec<double, 2>& x) { return x[0]; }, Vec<double, 2>::Zero().eval(), o);
    REQUIRE(r.status == CmaesStatus::TolFacUpX);
  }
  SECTION("tolupsigma fires when sigma explodes while C does not") {
    auto o = no_tolerance_options(1.0, 1, 100000);
    o.tol_up_sigma = 1e6;
    const auto r = cmaes_minimize([](const Vec<double, 2>& x) { return x[0]; }, Vec<double, 2>::Zero().eval(), o);
    REQUIRE(r.status == CmaesStatus::TolUpSigma);
  }
  SECTION("stagnation on a noisy objective") {
    auto o = no_tolerance_options(1.0, 3, 5000);
    o.tol_stagnation = 0;  // pycma's default window
    Rng noise(9);
    const auto r = cmaes_minimize([&](const Vec<double, 2>& x) { return x.squaredNorm() + noise.uniform(); },
                                  Vec<double, 2>::Constant(2.0).eval(), o);
    REQUIRE(r.status == CmaesStatus::Stagnation);
    REQUIRE(r.iterations < 5000);
  }
  SECTION("conditioncov on an extremely ill-conditioned ellipsoid") {
    auto o = no_tolerance_options(1.0, 3, 20000);
    o.tol_condition = 1e14;
    const auto r = cmaes_minimize(Ellipsoid{1e20}, Vec<double, 3>::Constant(1.0).eval(), o);
    REQUIRE(r.status == CmaesStatus::ConditionCov);
  }
  SECTION("no-effect criteria end a run that has converged to machine precision") {
    auto o = no_tolerance_options(0.5, 3, 20000);
    o.tol_no_effect = true;
    const auto r = cmaes_minimize([](const Vec<double, 3>& x) { return (x - Vec<double, 3>(1, 2, 3)).squaredNorm(); },
                                  Vec<double, 3>::Zero().eval(), o);
    REQUIRE((r.status == CmaesStatus::NoEffectAxis || r.status == CmaesStatus::NoEffectCoord));
    REQUIRE((r.x - Vec<double, 3>(1, 2, 3)).norm() < 1e-10);
  }
  SECTION("every status has a distinct name") {
    std::set<std::string> names;
    for (int s = 0; s <= int(CmaesStatus::InvalidTell); ++s) names.insert(to_string(CmaesStatus(s)));
    REQUIRE(names.size() == std::size_t(CmaesStatus::InvalidTell) + 1);
    REQUIRE(names.count("unknown") == 0);
  }
}

TEST_CASE("optim: NaN objective values are ranked worst and counted", "[optim][cmaes]") {
  // NaN on a half space the search starts next to.
  auto f = [](const Vec<double, 3>& x) {
    return x[0] > 1.2 ? std::numeric_limits<double>::quiet_NaN() : (x - Vec<double, 3>(-1, 0, 1)).squaredNorm();
  };
  const auto r = cmaes_minimize(f, Vec<double, 3>::Constant(1.0).eval(), target_options(1.0, 1e-10, 5));
  REQUIRE(r.status == CmaesStatus::FTarget);
  REQUIRE(r.nan_evaluations > 0);
  REQUIRE(r.nan_evaluations < r.evaluations);
  REQUIRE(r.f <= 1e-10);
  // An objective that is NaN everywhere stops after one population, distribution untouched.
  Cmaes<double, 3> es(Vec<double, 3>::Zero(), CmaesOptions<double>{});
  es.ask();
  es.fitness().setConstant(std::numeric_limits<double>::quiet_NaN());
  REQUIRE(es.tell(es.fitness()) == CmaesStatus::NanFitness);
  REQUIRE(es.evaluations() == es.lambda());
  REQUIRE(es.nan_evaluations() == es.lambda());
  REQUIRE(es.user_mean() == Vec<double, 3>::Zero());
  REQUIRE(std::isnan(es.best_f()));
}

TEST_CASE("optim: with bounds every evaluated point and every result stays inside", "[optim][cmaes]") {
  // Optimum of the unbounded problem outside the box: the constrained optimum is on the boundary.
  CmaesOptions<double> o = target_options(0.5, -1, 11);
  o.lower = Eigen::Vector4d(-1, -1, 0, -std::numeric_limits<double>::infinity());
  o.upper = Eigen::Vector4d(1, 1, std::numeric_limits<double>::infinity(), 0.5);
  const Eigen::Vector4d target(5, -0.5, -3, 2);
  const Eigen::Vector4d expected(1, -0.5, 0, 0.5);
  Cmaes<double, 4> es(Vec<double, 4>(0.9, 0, 0.0, 0.5), o);  // x0 on / near the bounds is allowed
  bool inside = true;
  while (es.status() == CmaesStatus::Running) {
    const auto& X = es.ask();
    for (int k = 0; k < es.lambda(); ++k) {
      for (int i = 0; i < 4; ++i) inside = inside && X(i, k) >= o.lower[i] && X(i, k) <= o.upper[i];
      es.fitness()[k] = (X.col(k) - target).squaredNorm();
    }
    es.tell(es.fitness());
    const auto m = es.user_mean();
    for (int i = 0; i < 4; ++i) inside = inside && m[i] >= o.lower[i] && m[i] <= o.upper[i];
  }
  REQUIRE(inside);
  REQUIRE((es.best_x() - expected).cwiseAbs().maxCoeff() < 1e-5);
  REQUIRE((es.user_mean() - expected).cwiseAbs().maxCoeff() < 1e-4);
  // The interior optimum is found exactly as without bounds (the map is the identity there).
  CmaesOptions<double> inner = target_options(0.3, 1e-12, 2);
  inner.lower = Eigen::Vector2d(-10, -10);
  inner.upper = Eigen::Vector2d(10, 10);
  const auto r = cmaes_minimize([](const Vec<double, 2>& x) { return (x - Vec<double, 2>(2, -3)).squaredNorm(); },
                                Vec<double, 2>(0, 0).eval(), inner);
  REQUIRE(r.status == CmaesStatus::FTarget);
}

TEST_CASE("optim: a periodic coordinate is searched on the circle", "[optim][cmaes]") {
  // Heading θ ∈ [−π, π): the optimum θ = 3.0 is closest to the start −3.0 across the seam.
  CmaesOptions<double> o = target_options(0.3, 1e-12, 3);
  o.lower = Eigen::Vector2d(-toorad::kPi, -1);
  o.upper = Eigen::Vector2d(toorad::kPi, 1);
  o.periodic = {0};
  bool wrapped = true;
  auto f = [&](const Vec<double, 2>& x) {
    wrapped = wrapped && x[0] >= -toorad::kPi && x[0] < toorad::kPi;
    return (1 - std::cos(x[0] - 3.0)) + x[1] * x[1];
  };
  const auto r = cmaes_minimize(f, Vec<double, 2>(-3.0 + 2 * toorad::kPi, 0.5).eval(), o);  // x0 is wrapped too
  REQUIRE(wrapped);
  REQUIRE(r.status == CmaesStatus::FTarget);
  REQUIRE(r.x[0] == Approx(3.0).margin(1e-5));
  REQUIRE(r.mean[0] >= -toorad::kPi);
  REQUIRE(r.mean[0] < toorad::kPi);
}

TEST_CASE("optim: per-coordinate initial standard deviations", "[optim][cmaes]") {
  CmaesOptions<double> o;
  o.sigma0 = 2.0;
  o.stds = Eigen::Vector4d(0.1, 0.1, 0.5, 0.01);
  o.lambda = 4000;
  Cmaes<double, 4> es(Vec<double, 4>::Zero(), o);
  const auto& X = es.ask();
  for (int i = 0; i < 4; ++i) {
    const double sd = std::sqrt(X.row(i).squaredNorm() / double(X.cols()));
    REQUIRE(sd == Approx(2.0 * o.stds[i]).epsilon(0.05));
  }
}

TEST_CASE("optim: mean learning rate and max_std options", "[optim][cmaes]") {
  CmaesOptions<double> o = target_options(0.5, 1e-8, 1);
  o.c_mean = 0.5;  // as TOORAD's authors ran pycma
  REQUIRE(cmaes_minimize(Sphere{}, Vec<double, 4>::Constant(3.0).eval(), o).status == CmaesStatus::FTarget);

  auto capped = no_tolerance_options(1.0, 1, 80);
  capped.max_std = 0.5;
  Cmaes<double, 3> es(Vec<double, 3>::Zero(), capped);
  double largest = 0;
  while (es.status() == CmaesStatus::Running) {
    const auto& X = es.ask();
    for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = X(0, k);  // pushes σ up
    es.tell(es.fitness());
    largest = std::max(largest, es.sigma() * std::sqrt(es.covariance().diagonal().maxCoeff()));
  }
  REQUIRE(largest <= 0.5 * (1 + 1e-12));
  REQUIRE(largest > 0.49);
}

TEST_CASE("optim: instances are isolated: interleaved or nested runs change nothing", "[optim][cmaes]") {
  const auto options = target_options(0.5, 1e-10, 21);
  const auto alone = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), options);

  // Interleaved step by step with another instance of the same seed.
  Cmaes<double, 4> a(Vec<double, 4>::Zero(), options), b(Vec<double, 4>::Constant(2.0), options);
  while (a.status() == CmaesStatus::Running) {
    const auto& Xa = a.ask();
    const auto& Xb = b.ask();
    for (int k = 0; k < a.lambda(); ++k) {
      a.fitness()[k] = Rosenbrock{}(Xa.col(k));
      b.fitness()[k] = Ellipsoid{}(Xb.col(k));
    }
    a.tell(a.fitness());
    if (b.status() == CmaesStatus::Running) b.tell(b.fitness());
  }
  REQUIRE(a.best_x() == alone.x);
  REQUIRE(a.evaluations() == alone.evaluations);

  // Nested: every outer evaluation runs a whole inner CMA-ES.
  auto outer = [&](const Vec<double, 4>& x) {
    const auto inner = cmaes_minimize(Sphere{}, Vec<double, 2>(x[0], x[1]).eval(), target_options(0.1, 1e-6, 1));
    return Rosenbrock{}(x) + 0.0 * inner.f;
  };
  const auto nested = cmaes_minimize(outer, Vec<double, 4>::Zero().eval(), options);
  REQUIRE(nested.x == alone.x);
  REQUIRE(nested.evaluations == alone.evaluations);
}

TEST_CASE("optim: deterministic for a seed; parallel evaluation equals serial", "[optim][cmaes]") {
  CmaesOptions<double> o = target_options(1.0, 1e-8, 99);
  o.lambda = 20;
  const auto serial = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o);
  const auto again = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o);
  REQUIRE(serial.x == again.x);
  REQUIRE(serial.f == again.f);
  REQUIRE(serial.evaluations == again.evaluations);
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    const auto parallel = cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o, &pool);
    REQUIRE(parallel.x == serial.x);
    REQUIRE(parallel.f == serial.f);
    REQUIRE(parallel.mean == serial.mean);
    REQUIRE(parallel.evaluations == serial.evaluations);
  }
  o.seed = 100;
  REQUIRE(cmaes_minimize(Rosenbrock{}, Vec<double, 4>::Zero().eval(), o).x != serial.x);
}

TEST_CASE("optim: dynamic size and float scalars", "[optim][cmaes]") {
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(6, 3.0);
  const auto r = cmaes_minimize(Sphere{}, x0, target_options(0.5, 1e-8, 1));
  REQUIRE(r.status == CmaesStatus::FTarget);
  REQUIRE(r.x.size() == 6);
  // Same algorithm as the fixed-size instance: evaluation counts agree.
  const auto fixed = cmaes_minimize(Sphere{}, Vec<double, 6>::Constant(3.0).eval(), target_options(0.5, 1e-8, 1));
  REQUIRE(double(r.evaluations) == Approx(double(fixed.evaluations)).epsilon(0.1));

  CmaesOptions<float> of;
  of.sigma0 = 0.5f;
  of.f_target = 1e-6f;
  const auto rf =
      cmaes_minimize([](const Vec<float, 4>& x) { return x.squaredNorm(); }, Vec<float, 4>::Constant(3.0f).eval(), of);
  REQUIRE(rf.status == CmaesStatus::FTarget);
}

TEST_CASE("optim: progress callback is called once per iteration", "[optim][cmaes]") {
  CmaesOptions<double> o = target_options(0.5, 1e-6, 1);
  int calls = 0;
  std::int64_t last_done = 0;
  o.progress = [&](const ProgressEvent& e) {
    ++calls;
    REQUIRE(e.stage == "cmaes");
    REQUIRE(e.done == last_done + 1);
    last_done = e.done;
  };
  const auto r = cmaes_minimize(Sphere{}, Vec<double, 3>::Constant(1.0).eval(), o);
  REQUIRE(calls == r.iterations);
}

TEST_CASE("optim: bad CMA-ES input is rejected with a message naming the field", "[optim][cmaes]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Vec<double, 2> x0(0.5, 0.5);
  struct Case {
    const char* expected;
    std::function<void(CmaesOptions<double>&, Vec<double, 2>&)> edit;
  };
  const std::vector<Case> cases = {
      {"x0[1] = nan", [&](auto&, auto& x) { x[1] = nan; }},
      {"x0[0] = inf", [&](auto&, auto& x) { x[0] = inf; }},
      {"CmaesOptions.sigma0 = 0", [](auto& o, auto&) { o.sigma0 = 0; }},
      {"CmaesOptions.sigma0 = -1", [](auto& o, auto&) { o.sigma0 = -1; }},
      {"CmaesOptions.sigma0 = nan", [&](auto& o, auto&) { o.sigma0 = nan; }},
      {"CmaesOptions.lambda = 1", [](auto& o, auto&) { o.lambda = 1; }},
      {"CmaesOptions.stds has size 3", [](auto& o, auto&) { o.stds = Eigen::Vector3d::Ones(); }},
      {"CmaesOptions.stds[1] = -0.1", [](auto& o, auto&) { o.stds = Eigen::Vector2d(1, -0.1); }},
      {"CmaesOptions.c_mean = 1.5", [](auto& o, auto&) { o.c_mean = 1.5; }},
      {"CmaesOptions.lower[0] = 1 is not below upper[0] = 0",
       [](auto& o, auto&) {
         o.lower = Eigen::Vector2d(1, 0);
         o.upper = Eigen::Vector2d(0, 1);
       }},
      {"CmaesOptions.lower has size 1", [](auto& o, auto&) { o.lower = Eigen::VectorXd::Zero(1); }},
      {"CmaesOptions.upper[1] = nan", [&](auto& o, auto&) { o.upper = Eigen::Vector2d(1, nan); }},
      {"x0[0] = 0.5 is outside the bounds [0.6, 1]",
       [](auto& o, auto&) {
         o.lower = Eigen::Vector2d(0.6, 0);
         o.upper = Eigen::Vector2d(1, 1);
       }},
      {"CmaesOptions.periodic contains 2", [](auto& o, auto&) { o.periodic = {2}; }},
      {"CmaesOptions.periodic coordinate 0 needs finite lower and upper", [](auto& o, auto&) { o.periodic = {0}; }},
      {"CmaesOptions.max_evaluations = 0", [](auto& o, auto&) { o.max_evaluations = 0; }},
      {"CmaesOptions.max_iterations = -1", [](auto& o, auto&) { o.max_iterations = -1; }},
      {"CmaesOptions.popsize_factor = 1", [](auto& o, auto&) { o.popsize_factor = 1; }},
      {"CmaesOptions.f_target is NaN", [&](auto& o, auto&) { o.f_target = nan; }},
      {"CmaesOptions.max_std = 0", [](auto& o, auto&) { o.max_std = 0; }},
      {"CmaesOptions.restart_from_random_x0 needs finite lower and upper bounds",
       [](auto& o, auto&) { o.restart_from_random_x0 = true; }},
  };
  int objective_calls = 0;
  auto f = [&](const Vec<double, 2>& x) { return ++objective_calls, x.squaredNorm(); };
  for (const Case& c : cases) {
    CmaesOptions<double> o;
    Vec<double, 2> x = x0;
    c.edit(o, x);
    CAPTURE(c.expected);
    REQUIRE_THROWS_AS(cmaes_minimize(f, x, o), InvalidArgument);
    REQUIRE_THROWS_WITH(cmaes_minimize(f, x, o), Catch::Contains(c.expected));
  }
  REQUIRE(objective_calls == 0);  // rejected before any evaluation
  REQUIRE_THROWS_WITH((Cmaes<double, Eigen::Dynamic>(Eigen::VectorXd(), CmaesOptions<double>{})),
                      Catch::Contains("x0 has size 0"));
}

TEST_CASE("optim: a fixed-size CMA-ES run allocates nothing after construction", "[optim][cmaes][alloc]") {
  CmaesOptions<double> o = target_options(0.5, 1e-10, 5);
  o.lambda = 20;
  o.lower = Eigen::Vector4d(-5, -5, -toorad::kPi, 0);
  o.upper = Eigen::Vector4d(5, 5, toorad::kPi, 0.3);
  o.periodic = {2};
  o.stds = Eigen::Vector4d(0.1, 0.1, 0.17, 0.02);
  const Vec<double, 4> x0(0.1, 0.6, 2.0, 0.25);
  const Vec<double, 4> target(0.3, 0.2, -3.0, 0.1);
  Cmaes<double, 4> es(x0, o);
  long count = 0;
  CmaesStatus status = CmaesStatus::Running;
  int runs = 0;
  {
    AllocScope scope;
    for (runs = 0; runs < 3; ++runs) {
      while (es.status() == CmaesStatus::Running) {
        const auto& X = es.ask();
        for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = (X.col(k) - target).squaredNorm();
        es.tell(es.fitness());
      }
      status = es.status();
      es.reset(x0);
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(status == CmaesStatus::FTarget);
  INFO("malloc counted too: " << malloc_counted());
  SUCCEED();
}

TEST_CASE("optim: dynamic-size CMA-ES allocations after construction are as documented", "[optim][cmaes][alloc]") {
  // n ≤ 4 (Jacobi): none. n > 4: Eigen's QL takes one malloc'ed workspace per decomposition.
  for (int n : {4, 10}) {
    CAPTURE(n);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(n, 1.0);
    Cmaes<double, Eigen::Dynamic> es(x0, target_options(0.5, 1e-8, 5));
    REQUIRE(es.parameters().eigen_gap == 1);
    long count = 0;
    {
      AllocScope scope;
      while (es.status() == CmaesStatus::Running) {
        const auto& X = es.ask();
        for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = X.col(k).squaredNorm();
        es.tell(es.fitness());
      }
      count = scope.count();
    }
    REQUIRE(es.status() == CmaesStatus::FTarget);
    const long expected = (n > 4 && malloc_counted()) ? long(es.iteration()) : 0;
    REQUIRE(count == expected);
  }
}

#ifdef NDEBUG  // debug builds assert on these caller errors instead
TEST_CASE("optim: misuse of tell ends the loop with invalidtell instead of reading out of bounds", "[optim][cmaes]") {
  Cmaes<double, 3> es(Vec<double, 3>::Zero(), CmaesOptions<double>{});
  REQUIRE(es.tell(es.fitness()) == CmaesStatus::InvalidTell);  // no ask()
  es.ask();
  const Eigen::VectorXd too_short = Eigen::VectorXd::Zero(es.lambda() - 1);
  REQUIRE(es.tell(too_short) == CmaesStatus::InvalidTell);
  REQUIRE(es.evaluations() == 0);
  REQUIRE(es.user_mean() == Vec<double, 3>::Zero());
  // A correct tell continues the run.
  es.fitness().setLinSpaced(es.lambda(), 0.0, 1.0);
  REQUIRE(es.tell(es.fitness()) == CmaesStatus::Running);
  REQUIRE(es.evaluations() == es.lambda());
}
#endif

TEST_CASE("optim: reset restarts the run exactly", "[optim][cmaes]") {
  const auto options = target_options(0.5, 1e-8, 8);
  Cmaes<double, 4> es(Vec<double, 4>::Constant(3.0), options);
  auto run = [&] {
    while (es.status() == CmaesStatus::Running) {
      const auto& X = es.ask();
      for (int k = 0; k < es.lambda(); ++k) es.fitness()[k] = Ellipsoid{}(X.col(k));
      es.tell(es.fitness());
    }
    return std::make_pair(es.best_x(), es.evaluations());
  };
  const auto first = run();
  es.reset(Vec<double, 4>::Constant(3.0));
  REQUIRE(es.status() == CmaesStatus::Running);
  REQUIRE(es.iteration() == 0);
  const auto second = run();
  REQUIRE(first == second);
}
