#pragma once
/// @file
/// Active (μ/μ_w, λ)-CMA-ES with pycma's default parameters, ask/tell and minimize interfaces,
/// box bounds, periodic coordinates, pycma's termination criteria and IPOP/BIPOP restarts.
///
/// Algorithm: Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772, 2016), with
/// pycma 4.4's constants (see cmaes_parameters.hpp). Deliberate deviations from pycma, each
/// documented where it happens:
/// - NaN objective values are ranked worst and counted (pycma resamples them); a population that is
///   entirely NaN stops the run with CmaesStatus::NanFitness and leaves the distribution unchanged.
/// - tol_x compares |p_c| (pycma, libcmaes and c-cmaes compare the signed p_c).
/// - Stagnation is judged over a sliding window of `tol_stagnation` iterations (see CmaesOptions).
/// - Per-coordinate initial standard deviations σ0·stds_i are realized as C0 = diag(stds²) (pycma
///   rescales coordinates instead); the two are equivalent by the affine invariance of CMA-ES.
/// - Every run draws from its own generator (toorad::Rng): no global state, so instances can be
///   interleaved or nested and give exactly the results they give alone.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/symmetric_eigen_solver.hpp"
#include "toorad/core/types.hpp"
#include "toorad/optim/cmaes_parameters.hpp"

namespace toorad {

/// Why a CMA-ES run stopped (or Running). Names follow pycma's termination criteria.
enum class CmaesStatus {
  Running,         ///< no criterion met yet
  FTarget,         ///< best f ≤ f_target
  MaxEvaluations,  ///< evaluation budget used up (global over restarts)
  MaxIterations,   ///< iteration limit of the run reached
  TolFun,          ///< range of this population's f and of the recent best f both < tol_fun
  TolHistFun,      ///< range of the best f over the last 10 + ⌈30n/λ⌉ iterations < tol_hist_fun
  TolX,            ///< every σ√C_ii and σ|p_c,i| < tol_x
  TolUpSigma,      ///< σ/σ0 > tol_up_sigma · √(λ_max(C)/λ_max(C0)): the step size diverges
  TolFacUpX,       ///< some σ√C_ii > tol_fac_up_x · σ0·stds_i: σ0 was far too small
  Stagnation,      ///< no improvement of the median best and median f over tol_stagnation iterations
  ConditionCov,    ///< condition number of C > tol_condition (or C lost positive definiteness)
  NoEffectAxis,    ///< adding 0.1σ along a principal axis does not change the mean
  NoEffectCoord,   ///< adding 0.2σ√C_ii to a coordinate does not change the mean
  FlatFitness,     ///< best f equals the f ranked ⌊0.1 + λ/4⌋ (0-based) for > tol_flat_fitness iterations
  NanFitness,      ///< every objective value of a population was NaN
  InvalidTell,     ///< tell() without a preceding ask(), or with a fitness vector whose size is not λ
};

/// The criterion's name as pycma spells it ("ftarget", "tolfun", …; "running" for Running).
constexpr const char* to_string(CmaesStatus status) noexcept {
  switch (status) {
    case CmaesStatus::Running:
      return "running";
    case CmaesStatus::FTarget:
      return "ftarget";
    case CmaesStatus::MaxEvaluations:
      return "maxfevals";
    case CmaesStatus::MaxIterations:
      return "maxiter";
    case CmaesStatus::TolFun:
      return "tolfun";
    case CmaesStatus::TolHistFun:
      return "tolfunhist";
    case CmaesStatus::TolX:
      return "tolx";
    case CmaesStatus::TolUpSigma:
      return "tolupsigma";
    case CmaesStatus::TolFacUpX:
      return "tolfacupx";
    case CmaesStatus::Stagnation:
      return "tolstagnation";
    case CmaesStatus::ConditionCov:
      return "conditioncov";
    case CmaesStatus::NoEffectAxis:
      return "noeffectaxis";
    case CmaesStatus::NoEffectCoord:
      return "noeffectcoord";
    case CmaesStatus::FlatFitness:
      return "tolflatfitness";
    case CmaesStatus::NanFitness:
      return "nanfitness";
    case CmaesStatus::InvalidTell:
      return "invalidtell";
  }
  return "unknown";
}

/// Restart strategy of cmaes_minimize().
enum class CmaesRestarts {
  None,   ///< one run
  Ipop,   ///< restart with λ multiplied by popsize_factor each time (Auger & Hansen 2005)
  Bipop,  ///< interleave IPOP runs with small-population, small-σ runs (Hansen 2009)
};

/// Options of a CMA-ES run. Defaults are pycma's. A tolerance ≤ 0 turns its criterion off.
/// Vectors are empty or of size n (the dimension of x0).
template <class Scalar>
struct CmaesOptions {
  Scalar sigma0 = 1;   ///< initial step size (> 0)
  VecX<Scalar> stds;   ///< per-coordinate multipliers of sigma0 (each > 0); empty = all 1
  int lambda = 0;      ///< population size; 0 = 4 + ⌊3 ln n⌋
  int mu = 0;          ///< parents; 0 = ⌊λ/2⌋
  Scalar c_mean = 1;   ///< learning rate of the mean, in (0, 1] (pycma's CMA_cmean)
  bool active = true;  ///< active CMA (negative weights for the worst candidates)
  VecX<Scalar> lower;  ///< lower bounds; −inf entries = unbounded below; empty = none
  VecX<Scalar> upper;  ///< upper bounds; +inf entries = unbounded above; empty = none
  /// Indices of periodic coordinates (e.g. a heading). Such a coordinate is not bounded but reported
  /// and evaluated in [lower_i, upper_i), which must both be finite; x0_i may lie outside and is
  /// wrapped.
  std::vector<int> periodic;
  int max_iterations = 0;                                                   ///< per run; 0 = 100 + 150 (n+3)²/√λ
  std::int64_t max_evaluations = std::numeric_limits<std::int64_t>::max();  ///< global budget
  Scalar f_target = -std::numeric_limits<Scalar>::infinity();               ///< stop when best f ≤ f_target
  Scalar tol_fun = Scalar(1e-11);
  Scalar tol_hist_fun = Scalar(1e-12);
  Scalar tol_x = Scalar(1e-11);
  /// Stagnation window in iterations; 0 = ⌊100 + 100 n^1.5/λ⌋ (pycma's tolstagnation); < 0 = off.
  /// After that many iterations the run stops when, within the last window, neither the median of
  /// the 20 newest iteration-best values nor that of the 20 newest iteration medians is below the
  /// same median over the 20 oldest.
  int tol_stagnation = 0;
  Scalar tol_condition = Scalar(1e14);
  Scalar tol_up_sigma = Scalar(1e20);
  Scalar tol_fac_up_x = Scalar(1e3);
  int tol_flat_fitness = 1;   ///< consecutive flat iterations tolerated; < 0 = off
  bool tol_no_effect = true;  ///< NoEffectAxis / NoEffectCoord criteria
  /// Upper limit on every coordinate's standard deviation σ√C_ii (σ is reduced to respect it).
  Scalar max_std = std::numeric_limits<Scalar>::infinity();
  std::uint64_t seed = 1;  ///< every random draw of the run derives from it
  CmaesRestarts restarts = CmaesRestarts::None;
  int max_restarts = 9;    ///< restarts after the first run
  int popsize_factor = 2;  ///< λ multiplier per IPOP (large-regime) restart, ≥ 2
  /// Start each restart from a point drawn uniformly in the bounds (all must be finite) instead of x0.
  bool restart_from_random_x0 = false;
  /// Called once per iteration by cmaes_minimize (stage "cmaes", done = iterations so far of the
  /// current run, total = its iteration limit, best = best f so far).
  ProgressCallback progress;
};

/// What cmaes_minimize returns. Points are in user space: inside the bounds, periodic coordinates
/// wrapped.
template <class Scalar, int N>
struct CmaesResult {
  Vec<Scalar, N> x;                                     ///< best evaluated point (over all runs)
  Scalar f = std::numeric_limits<Scalar>::quiet_NaN();  ///< its objective value
  Vec<Scalar, N> mean;                                  ///< final mean of the last run
  Scalar sigma = 0;                                     ///< final step size of the last run
  std::int64_t evaluations = 0;                         ///< objective calls, all runs
  std::int64_t nan_evaluations = 0;                     ///< of which returned NaN
  int iterations = 0;                                   ///< iterations, all runs
  int restarts = 0;                                     ///< restarts performed
  CmaesStatus status = CmaesStatus::Running;            ///< why the last run stopped
};

namespace detail {
/// Settings that differ between the runs of a restart sequence.
template <class Scalar>
struct CmaesRunSetup {
  int lambda = 0;
  Scalar sigma0 = 0;
  std::uint64_t stream = 0;
  std::int64_t max_evaluations = 0;
};
}  // namespace detail

/// One CMA-ES run with an ask/tell interface.
///
/// @tparam Scalar float or double.
/// @tparam N dimension, fixed or Eigen::Dynamic (then taken from x0).
///
/// Usage: `while (es.status() == CmaesStatus::Running) { auto& X = es.ask(); …fill
/// es.fitness()…; es.tell(es.fitness()); }`. Candidates are the columns of ask()'s matrix, in user
/// space (inside the bounds); fitness values are given in the same order.
///
/// Allocation: only in the constructor (population, weights, histories). For fixed N, ask(),
/// tell() and reset() allocate nothing. For N = Eigen::Dynamic the same holds up to n = 4; above,
/// Eigen's QL eigensolver allocates one workspace vector per decomposition (once per iteration).
/// Thread-safety: an instance is not shared between threads; distinct instances are independent.
template <class Scalar, int N>
class Cmaes {
 public:
  using VecN = Vec<Scalar, N>;
  using MatN = Mat<Scalar, N, N>;
  using Population = Eigen::Matrix<Scalar, N, Eigen::Dynamic>;

  /// Validates `options` and x0 and sets up the run.
  /// @param x0 start point (size n), finite and inside the bounds (periodic coordinates: wrapped).
  /// @throws InvalidArgument naming the offending field and value.
  Cmaes(const VecN& x0, const CmaesOptions<Scalar>& options)
      : Cmaes(x0, options, detail::CmaesRunSetup<Scalar>{options.lambda, options.sigma0, 0, options.max_evaluations}) {}

  /// As above with run-specific settings (used by restart strategies).
  Cmaes(const VecN& x0, const CmaesOptions<Scalar>& options, const detail::CmaesRunSetup<Scalar>& run)
      : n_(validated_dimension(x0)),
        params_(cmaes_parameters<Scalar>(n_, run.lambda, options.mu, options.active)),
        eigen_solver_(n_) {
    validate(x0, options, run);
    const int lambda = params_.lambda;
    const auto nn = static_cast<Eigen::Index>(n_);
    sigma0_ = run.sigma0;
    stds0_.setOnes(nn);
    if (options.stds.size() != 0) stds0_ = options.stds;
    c_mean_ = options.c_mean;
    f_target_ = options.f_target;
    tol_fun_ = options.tol_fun;
    tol_hist_fun_ = options.tol_hist_fun;
    tol_x_ = options.tol_x;
    tol_condition_ = options.tol_condition;
    tol_up_sigma_ = options.tol_up_sigma;
    tol_fac_up_x_ = options.tol_fac_up_x;
    tol_flat_fitness_ = options.tol_flat_fitness;
    tol_no_effect_ = options.tol_no_effect;
    max_std_ = options.max_std;
    seed_ = options.seed;
    stream_ = run.stream;
    max_evaluations_ = run.max_evaluations;
    constexpr double kIntMax = std::numeric_limits<int>::max();
    max_iterations_ =
        options.max_iterations != 0
            ? options.max_iterations
            : static_cast<int>(std::min(kIntMax, 100.0 + 150.0 * (n_ + 3.0) * (n_ + 3.0) / std::sqrt(double(lambda))));
    const int stagnation =
        options.tol_stagnation != 0
            ? options.tol_stagnation
            : static_cast<int>(std::min(kIntMax, 100.0 + 100.0 * std::pow(double(n_), 1.5) / lambda));
    // A window longer than the run could never fill: it is capped at max_iterations.
    stagnation_window_ =
        stagnation < 0 ? 0 : std::max(std::min(stagnation, max_iterations_), 2 * kStagnationMedianCount);

    kind_.setConstant(nn, kFree);
    lower_.setConstant(nn, -std::numeric_limits<Scalar>::infinity());
    upper_.setConstant(nn, std::numeric_limits<Scalar>::infinity());
    margin_lower_.setZero(nn);
    margin_upper_.setZero(nn);
    if (options.lower.size() != 0) lower_ = options.lower;
    if (options.upper.size() != 0) upper_ = options.upper;
    for (int i = 0; i < n_; ++i) {
      const bool has_lower = std::isfinite(lower_[i]);
      const bool has_upper = std::isfinite(upper_[i]);
      kind_[i] = has_lower ? (has_upper ? kBoth : kLowerOnly) : (has_upper ? kUpperOnly : kFree);
      const Scalar half_range =
          has_lower && has_upper ? (upper_[i] - lower_[i]) / 2 : std::numeric_limits<Scalar>::infinity();
      if (has_lower) margin_lower_[i] = std::min(half_range, (1 + std::abs(lower_[i])) / 20);
      if (has_upper) margin_upper_[i] = std::min(half_range, (1 + std::abs(upper_[i])) / 20);
    }
    for (int i : options.periodic) kind_[i] = kPeriodic;
    identity_map_ = (kind_.array() == kFree).all();

    population_.resize(nn, lambda);
    steps_.resize(nn, lambda);
    fitness_.resize(lambda);
    sorted_f_.resize(static_cast<std::size_t>(lambda));
    is_nan_.resize(static_cast<std::size_t>(lambda));
    order_.resize(static_cast<std::size_t>(lambda));
    hist_len_ = 10 + static_cast<int>(std::ceil(30.0 * n_ / lambda));
    hist_best_.resize(static_cast<std::size_t>(hist_len_));
    stag_best_.resize(static_cast<std::size_t>(stagnation_window_));
    stag_median_.resize(static_cast<std::size_t>(stagnation_window_));
    for (VecN* v : {&mean_, &p_sigma_, &p_c_, &D_, &y_w_, &work_, &work2_, &scaled_normal_, &best_x_}) v->resize(nn);
    C_.resize(nn, nn);
    B_.resize(nn, nn);
    reset(x0);
  }

  /// Restarts the run from x0 with the same options, λ and seed stream, reusing all storage.
  /// @pre x0 satisfies the constructor's requirements (checked in debug builds only).
  /// Allocation: none. Complexity: O(n² + λ).
  void reset(const VecN& x0) noexcept {
    TOORAD_ASSERT(x0.size() == n_);
    rng_ = Rng(seed_, stream_);
    for (int i = 0; i < n_; ++i) mean_[i] = to_internal(i, x0[i]);
    sigma_ = sigma0_;
    C_ = stds0_.array().square().matrix().asDiagonal();
    B_.setIdentity(n_, n_);
    D_ = stds0_;
    eigen_solver_.reset_basis();
    p_sigma_.setZero(n_);
    p_c_.setZero(n_);
    max_eig0_ = stds0_.array().square().maxCoeff();
    iteration_ = 0;
    evaluations_ = 0;
    nan_evaluations_ = 0;
    last_eigen_iteration_ = 0;
    flat_iterations_ = 0;
    hist_count_ = 0;
    stag_count_ = 0;
    asked_ = false;
    eigen_failed_ = false;
    status_ = CmaesStatus::Running;
    best_f_ = std::numeric_limits<Scalar>::quiet_NaN();
    for (int i = 0; i < n_; ++i) best_x_[i] = to_user(i, mean_[i]);
  }

  /// Samples a new population and returns it: column k is candidate k in user space.
  /// Allocation: none. Complexity: O(λ n²).
  const Population& ask() noexcept {
    const Scalar* d = D_.data();
    for (int k = 0; k < params_.lambda; ++k) {
      for (int i = 0; i < n_; ++i) scaled_normal_[i] = d[i] * static_cast<Scalar>(rng_.normal());
      steps_.col(k).noalias() = B_ * scaled_normal_;
      if (identity_map_) {
        population_.col(k) = mean_ + sigma_ * steps_.col(k);
      } else {
        for (int i = 0; i < n_; ++i) population_(i, k) = to_user(i, mean_[i] + sigma_ * steps_(i, k));
      }
    }
    asked_ = true;
    return population_;
  }

  /// Buffer of size λ the caller may fill with the fitness of ask()'s candidates before tell().
  VecX<Scalar>& fitness() noexcept { return fitness_; }

  /// Updates the distribution from the fitness of the population returned by the last ask()
  /// (lower is better; NaN is ranked worst) and evaluates the termination criteria.
  /// @param fitness size λ, in candidate order (any Eigen vector expression, e.g. fitness()).
  /// @pre ask() was called since the last tell(), and fitness.size() == λ. Otherwise the
  ///      distribution is left unchanged and the status becomes InvalidTell (a terminal status, so
  ///      a `while (status() == Running)` loop ends); debug builds assert.
  /// @return status() after the update.
  /// Allocation: none. Complexity: O(λ n² + λ log λ), plus O(n³) for an eigendecomposition every
  /// params().eigen_gap iterations.
  template <class Derived>
  CmaesStatus tell(const Eigen::DenseBase<Derived>& fitness) noexcept {
    TOORAD_ASSERT(asked_ && "Cmaes::tell without a preceding ask");
    TOORAD_ASSERT(fitness.size() == params_.lambda);
    if (!asked_ || fitness.size() != params_.lambda) {
      status_ = CmaesStatus::InvalidTell;
      return status_;
    }
    asked_ = false;
    const int lambda = params_.lambda;
    int nan_count = 0;
    for (int k = 0; k < lambda; ++k) {
      const Scalar f = fitness.derived().coeff(k);
      const bool nan = std::isnan(f);
      is_nan_[static_cast<std::size_t>(k)] = nan;
      fitness_[k] = f;
      order_[static_cast<std::size_t>(k)] = k;
      nan_count += nan;
    }
    evaluations_ += lambda;
    nan_evaluations_ += nan_count;
    if (nan_count == lambda) {
      ++iteration_;
      status_ = CmaesStatus::NanFitness;
      return status_;
    }
    // Rank: non-NaN before NaN, then by value, ties by index (never compares NaN with <).
    std::sort(order_.begin(), order_.end(), [this](int a, int b) {
      const bool na = is_nan_[static_cast<std::size_t>(a)];
      const bool nb = is_nan_[static_cast<std::size_t>(b)];
      if (na != nb) return nb;
      if (!na && fitness_[a] != fitness_[b]) return fitness_[a] < fitness_[b];
      return a < b;
    });
    for (int k = 0; k < lambda; ++k)
      sorted_f_[static_cast<std::size_t>(k)] = fitness_[order_[static_cast<std::size_t>(k)]];
    const int best_k = order_[0];
    if (std::isnan(best_f_) || sorted_f_[0] < best_f_) {
      best_f_ = sorted_f_[0];
      best_x_ = population_.col(best_k);
    }
    update_distribution();
    ++iteration_;
    record_history(lambda - nan_count);
    if (iteration_ - last_eigen_iteration_ >= params_.eigen_gap) decompose();
    status_ = evaluate_termination(lambda - nan_count);
    return status_;
  }

  /// Current status (Running until a criterion is met).
  CmaesStatus status() const noexcept { return status_; }
  /// Dimension n.
  int dimension() const noexcept { return n_; }
  /// Population size λ.
  int lambda() const noexcept { return params_.lambda; }
  /// The strategy parameters in use.
  const CmaesParameters<Scalar>& parameters() const noexcept { return params_; }
  /// Completed iterations (tell() calls).
  int iteration() const noexcept { return iteration_; }
  /// Iteration limit of this run.
  int max_iterations() const noexcept { return max_iterations_; }
  /// Objective values received so far (NaN included).
  std::int64_t evaluations() const noexcept { return evaluations_; }
  /// Objective values that were NaN.
  std::int64_t nan_evaluations() const noexcept { return nan_evaluations_; }
  /// Best evaluated point (user space); x0 before the first tell().
  const VecN& best_x() const noexcept { return best_x_; }
  /// Its objective value (NaN before the first tell()).
  Scalar best_f() const noexcept { return best_f_; }
  /// Step size σ.
  Scalar sigma() const noexcept { return sigma_; }
  /// Covariance matrix C (internal coordinates; the distribution is N(m, σ² C)).
  const MatN& covariance() const noexcept { return C_; }
  /// Square roots of C's eigenvalues at the last decomposition.
  const VecN& axis_lengths() const noexcept { return D_; }
  /// Distribution mean in user space (inside the bounds, periodic coordinates wrapped).
  VecN user_mean() const noexcept {
    VecN m = mean_;
    for (int i = 0; i < n_; ++i) m[i] = to_user(i, mean_[i]);
    return m;
  }

 private:
  static constexpr int kStagnationMedianCount = 20;
  enum Kind : unsigned char { kFree, kLowerOnly, kUpperOnly, kBoth, kPeriodic };

  static int validated_dimension(const VecN& x0) {
    TOORAD_CHECK(x0.size() >= 1, "x0 has size ", x0.size(), ": the dimension must be >= 1");
    return static_cast<int>(x0.size());
  }

  void validate(const VecN& x0, const CmaesOptions<Scalar>& o, const detail::CmaesRunSetup<Scalar>& run) const {
    const auto n = static_cast<Eigen::Index>(n_);
    for (Eigen::Index i = 0; i < n; ++i)
      TOORAD_CHECK(std::isfinite(x0[i]), "x0[", i, "] = ", x0[i], ": must be finite");
    TOORAD_CHECK(std::isfinite(run.sigma0) && run.sigma0 > 0, "CmaesOptions.sigma0 = ", run.sigma0,
                 ": must be finite and > 0");
    TOORAD_CHECK(o.stds.size() == 0 || o.stds.size() == n, "CmaesOptions.stds has size ", o.stds.size(),
                 ": must be empty or n = ", n);
    for (Eigen::Index i = 0; i < o.stds.size(); ++i)
      TOORAD_CHECK(std::isfinite(o.stds[i]) && o.stds[i] > 0, "CmaesOptions.stds[", i, "] = ", o.stds[i],
                   ": must be finite and > 0");
    TOORAD_CHECK(std::isfinite(o.c_mean) && o.c_mean > 0 && o.c_mean <= 1, "CmaesOptions.c_mean = ", o.c_mean,
                 ": must be in (0, 1]");
    TOORAD_CHECK(o.lower.size() == 0 || o.lower.size() == n, "CmaesOptions.lower has size ", o.lower.size(),
                 ": must be empty or n = ", n);
    TOORAD_CHECK(o.upper.size() == 0 || o.upper.size() == n, "CmaesOptions.upper has size ", o.upper.size(),
                 ": must be empty or n = ", n);
    std::vector<bool> periodic(static_cast<std::size_t>(n), false);
    for (int i : o.periodic) {
      TOORAD_CHECK(i >= 0 && i < n, "CmaesOptions.periodic contains ", i, ": not a coordinate index in [0, ", n, ")");
      TOORAD_CHECK(!periodic[static_cast<std::size_t>(i)], "CmaesOptions.periodic lists ", i, " twice");
      periodic[static_cast<std::size_t>(i)] = true;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar lo = o.lower.size() ? o.lower[i] : -std::numeric_limits<Scalar>::infinity();
      const Scalar hi = o.upper.size() ? o.upper[i] : std::numeric_limits<Scalar>::infinity();
      TOORAD_CHECK(!std::isnan(lo) && lo != std::numeric_limits<Scalar>::infinity(), "CmaesOptions.lower[", i,
                   "] = ", lo, ": must be finite or -inf");
      TOORAD_CHECK(!std::isnan(hi) && hi != -std::numeric_limits<Scalar>::infinity(), "CmaesOptions.upper[", i,
                   "] = ", hi, ": must be finite or +inf");
      TOORAD_CHECK(lo < hi, "CmaesOptions.lower[", i, "] = ", lo, " is not below upper[", i, "] = ", hi);
      if (periodic[static_cast<std::size_t>(i)]) {
        TOORAD_CHECK(std::isfinite(lo) && std::isfinite(hi), "CmaesOptions.periodic coordinate ", i,
                     " needs finite lower and upper (its period), got [", lo, ", ", hi, ")");
      } else {
        TOORAD_CHECK(x0[i] >= lo && x0[i] <= hi, "x0[", i, "] = ", x0[i], " is outside the bounds [", lo, ", ", hi,
                     "]");
      }
    }
    TOORAD_CHECK(o.max_iterations >= 0, "CmaesOptions.max_iterations = ", o.max_iterations,
                 ": must be >= 0 (0 = default)");
    TOORAD_CHECK(run.max_evaluations > 0, "CmaesOptions.max_evaluations = ", run.max_evaluations, ": must be > 0");
    TOORAD_CHECK(!std::isnan(o.f_target), "CmaesOptions.f_target is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_fun), "CmaesOptions.tol_fun is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_hist_fun), "CmaesOptions.tol_hist_fun is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_x), "CmaesOptions.tol_x is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_condition), "CmaesOptions.tol_condition is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_up_sigma), "CmaesOptions.tol_up_sigma is NaN");
    TOORAD_CHECK(!std::isnan(o.tol_fac_up_x), "CmaesOptions.tol_fac_up_x is NaN");
    TOORAD_CHECK(!std::isnan(o.max_std) && o.max_std > 0, "CmaesOptions.max_std = ", o.max_std, ": must be > 0");
    TOORAD_CHECK(o.max_restarts >= 0, "CmaesOptions.max_restarts = ", o.max_restarts, ": must be >= 0");
    TOORAD_CHECK(o.popsize_factor >= 2, "CmaesOptions.popsize_factor = ", o.popsize_factor, ": must be >= 2");
    if (o.restart_from_random_x0) {
      for (Eigen::Index i = 0; i < n; ++i)
        TOORAD_CHECK(o.lower.size() && o.upper.size() && std::isfinite(o.lower[i]) && std::isfinite(o.upper[i]),
                     "CmaesOptions.restart_from_random_x0 needs finite lower and upper bounds; coordinate ", i,
                     " has none");
    }
  }

  // --- boundary handling -------------------------------------------------------------------
  // Bounded coordinates use the linear–quadratic transform of c-cmaes/pycma's BoundTransform: the
  // identity on [lb + al, ub − au], quadratic in the margins al, au (= min((ub−lb)/2, (1+|b|)/20)),
  // mirrored and periodic outside, so R is mapped onto [lb, ub] continuously with a continuous
  // derivative. Periodic coordinates are wrapped into [lower, upper).

  Scalar to_user(int i, Scalar x) const noexcept {
    const Scalar lb = lower_[i];
    const Scalar ub = upper_[i];
    const Scalar al = margin_lower_[i];
    const Scalar au = margin_upper_[i];
    // Quadratic arcs that meet the identity at lb + al (ub − au) and have slope 0 at lb − al (ub + au).
    auto lower_arc = [&](Scalar y) { return lb + (y - (lb - al)) * (y - (lb - al)) / (4 * al); };
    auto upper_arc = [&](Scalar y) { return ub - (y - (ub + au)) * (y - (ub + au)) / (4 * au); };
    switch (static_cast<Kind>(kind_[i])) {
      case kFree:
        return x;
      case kPeriodic: {
        const Scalar period = ub - lb;
        Scalar t = x - lb;
        t -= period * std::floor(t / period);
        if (t < 0) t += period;  // rounding
        if (!(t < period)) t = 0;
        return lb + t;
      }
      case kLowerOnly:
        if (x < lb - al) x = 2 * (lb - al) - x;
        return x < lb + al ? lower_arc(x) : x;
      case kUpperOnly:
        if (x > ub + au) x = 2 * (ub + au) - x;
        return x > ub - au ? upper_arc(x) : x;
      case kBoth: {
        const Scalar start = lb - al;
        const Scalar width = ub - lb + al + au;
        Scalar t = x - start;
        t -= 2 * width * std::floor(t / (2 * width));
        if (t > width) t = 2 * width - t;
        const Scalar y = std::min(std::max(start + t, start), ub + au);
        if (y < lb + al) return lower_arc(y);
        if (y > ub - au) return upper_arc(y);
        return y;
      }
    }
    return x;
  }

  /// Inverse of to_user on [lb, ub]: the internal value whose image is the user value y.
  Scalar to_internal(int i, Scalar y) const noexcept {
    const Scalar lb = lower_[i];
    const Scalar ub = upper_[i];
    const Scalar al = margin_lower_[i];
    const Scalar au = margin_upper_[i];
    switch (static_cast<Kind>(kind_[i])) {
      case kFree:
        return y;
      case kPeriodic:
        return to_user(i, y);
      case kLowerOnly:
      case kUpperOnly:
      case kBoth:
        if (kind_[i] != kUpperOnly && y < lb + al) return lb - al + 2 * std::sqrt(al * std::max(y - lb, Scalar(0)));
        if (kind_[i] != kLowerOnly && y > ub - au) return ub + au - 2 * std::sqrt(au * std::max(ub - y, Scalar(0)));
        return y;
    }
    return y;
  }

  // --- the update ------------------------------------------------------------------------------

  void update_distribution() noexcept {
    const CmaesParameters<Scalar>& p = params_;
    const Scalar n = static_cast<Scalar>(n_);
    y_w_.setZero(n_);
    for (int i = 0; i < p.mu; ++i) y_w_.noalias() += p.weights[i] * steps_.col(order_[static_cast<std::size_t>(i)]);
    mean_.noalias() += (c_mean_ * sigma_) * y_w_;

    inv_sqrt_c_times(y_w_, work_);
    const Scalar cs = p.c_sigma;
    p_sigma_ = (1 - cs) * p_sigma_ + std::sqrt(cs * (2 - cs) * p.mu_eff) * work_;
    const Scalar generations = static_cast<Scalar>(iteration_ + 1);
    const Scalar norm_factor = 1 - std::pow(1 - cs, 2 * generations);
    const bool h_sigma = p_sigma_.squaredNorm() / norm_factor / n - 1 < 1 + 4 / (n + 1);
    const Scalar cc = p.c_c;
    p_c_ = (1 - cc) * p_c_;
    if (h_sigma) p_c_.noalias() += std::sqrt(cc * (2 - cc) * p.mu_eff) * y_w_;

    // C ← (1 + c1 δ(hσ) − c1 − cμ Σw) C + c1 p_c p_cᵀ + cμ Σ w°_i y_i y_iᵀ, where negative weights
    // are rescaled by n / ‖C^{-1/2} y_i‖² (tutorial eq. 46–47, pycma's sampler).
    const Scalar delta = h_sigma ? Scalar(0) : cc * (2 - cc);
    C_ *= 1 + p.c1 * delta - p.c1 - p.c_mu * p.sum_weights;
    C_.noalias() += p.c1 * (p_c_ * p_c_.transpose());
    for (int i = 0; i < p.lambda; ++i) {
      Scalar w = p.weights[i];
      if (w == 0) continue;
      const auto y = steps_.col(order_[static_cast<std::size_t>(i)]);
      if (w < 0) {
        inv_sqrt_c_times(y, work_);
        const Scalar norm_sq = work_.squaredNorm();
        w *= norm_sq > 0 ? n / norm_sq : Scalar(0);
      }
      C_.noalias() += (p.c_mu * w) * (y * y.transpose());
    }
    // Eigen's outer products scale one factor first, so (s·a_i)·a_j and (s·a_j)·a_i may differ in
    // the last bit: restore exact symmetry.
    C_.template triangularView<Eigen::StrictlyUpper>() = C_.transpose();

    // Cumulative step-size adaptation; ln σ changes by at most ±1 per iteration (as pycma).
    const Scalar log_change = (cs / p.d_sigma) * (p_sigma_.norm() / p.chi_n - 1);
    sigma_ *= std::exp(std::min(Scalar(1), std::max(Scalar(-1), log_change)));
    if (std::isfinite(max_std_)) {
      const Scalar largest = sigma_ * std::sqrt(C_.diagonal().maxCoeff());
      if (largest > max_std_) sigma_ *= max_std_ / largest;
    }
  }

  /// out = C^{-1/2} v = B D⁻¹ Bᵀ v at the last decomposition.
  template <class V>
  void inv_sqrt_c_times(const V& v, VecN& out) noexcept {
    work2_.noalias() = B_.transpose() * v;
    work2_.array() /= D_.array();
    out.noalias() = B_ * work2_;
  }

  void decompose() noexcept {
    last_eigen_iteration_ = iteration_;
    const bool converged = eigen_solver_.compute(C_);
    const VecN& ev = eigen_solver_.eigenvalues();
    if (!converged || !(ev.minCoeff() > 0) || !std::isfinite(ev.maxCoeff())) {
      eigen_failed_ = true;
      return;
    }
    eigen_failed_ = false;
    B_ = eigen_solver_.eigenvectors();
    D_ = ev.cwiseSqrt();
  }

  void record_history(int valid) noexcept {
    hist_best_[static_cast<std::size_t>(hist_count_ % hist_len_)] = sorted_f_[0];
    ++hist_count_;
    if (stagnation_window_ > 0) {
      const auto slot = static_cast<std::size_t>(stag_count_ % stagnation_window_);
      stag_best_[slot] = sorted_f_[0];
      stag_median_[slot] = sorted_f_[static_cast<std::size_t>((valid - 1) / 2)];
      ++stag_count_;
    }
  }

  Scalar history_range() const noexcept {
    const int count = std::min(hist_count_, hist_len_);
    Scalar lo = hist_best_[0], hi = hist_best_[0];
    for (int k = 1; k < count; ++k) {
      lo = std::min(lo, hist_best_[static_cast<std::size_t>(k)]);
      hi = std::max(hi, hist_best_[static_cast<std::size_t>(k)]);
    }
    return std::isfinite(lo) && std::isfinite(hi) ? hi - lo : std::numeric_limits<Scalar>::infinity();
  }

  /// Median of `kStagnationMedianCount` consecutive window entries starting `offset` iterations
  /// after the oldest one.
  Scalar window_median(const std::vector<Scalar>& ring, int offset) const noexcept {
    std::array<Scalar, kStagnationMedianCount> values{};
    const int oldest = stag_count_ - stagnation_window_;
    for (int k = 0; k < kStagnationMedianCount; ++k)
      values[static_cast<std::size_t>(k)] = ring[static_cast<std::size_t>((oldest + offset + k) % stagnation_window_)];
    const auto mid = values.begin() + kStagnationMedianCount / 2;
    std::nth_element(values.begin(), mid, values.end());
    const Scalar upper = *mid;
    const Scalar lower = *std::max_element(values.begin(), mid);
    return (lower + upper) / 2;
  }

  bool stagnated() const noexcept {
    if (stagnation_window_ == 0 || stag_count_ < stagnation_window_) return false;
    const int newest = stagnation_window_ - kStagnationMedianCount;
    for (const std::vector<Scalar>* ring : {&stag_best_, &stag_median_}) {
      const Scalar old_median = window_median(*ring, 0);
      const Scalar new_median = window_median(*ring, newest);
      if (!std::isfinite(new_median) || !std::isfinite(old_median)) return false;
      if (new_median < old_median) return false;
    }
    return true;
  }

  CmaesStatus evaluate_termination(int valid) noexcept {
    const Scalar best_now = sorted_f_[0];
    if (best_f_ <= f_target_) return CmaesStatus::FTarget;
    if (evaluations_ >= max_evaluations_) return CmaesStatus::MaxEvaluations;
    if (iteration_ >= max_iterations_) return CmaesStatus::MaxIterations;
    if (eigen_failed_) return CmaesStatus::ConditionCov;

    const auto diag = C_.diagonal();
    bool tol_x = tol_x_ > 0;
    for (int i = 0; i < n_ && tol_x; ++i)
      tol_x = sigma_ * std::sqrt(diag[i]) < tol_x_ && sigma_ * std::abs(p_c_[i]) < tol_x_;
    if (tol_x) return CmaesStatus::TolX;

    // Flat fitness first: a flat population satisfies tolfun trivially, and this name says more.
    if (tol_flat_fitness_ >= 0) {
      const int k = std::min(valid - 1, static_cast<int>(0.1 + params_.lambda / 4.0));
      flat_iterations_ = (best_now == sorted_f_[static_cast<std::size_t>(k)]) ? flat_iterations_ + 1 : 0;
      if (flat_iterations_ > tol_flat_fitness_) return CmaesStatus::FlatFitness;
    }

    const Scalar worst_now = sorted_f_[static_cast<std::size_t>(valid - 1)];
    const Scalar range_now = std::isfinite(best_now) && std::isfinite(worst_now)
                                 ? worst_now - best_now
                                 : std::numeric_limits<Scalar>::infinity();
    if (tol_fun_ > 0 && iteration_ >= 2 && range_now < tol_fun_ && history_range() < tol_fun_)
      return CmaesStatus::TolFun;
    if (tol_hist_fun_ > 0 && hist_count_ >= hist_len_ && history_range() < tol_hist_fun_)
      return CmaesStatus::TolHistFun;
    if (stagnated()) return CmaesStatus::Stagnation;

    const Scalar max_eig = D_.maxCoeff() * D_.maxCoeff();
    const Scalar min_eig = D_.minCoeff() * D_.minCoeff();
    if (tol_condition_ > 0 && max_eig > tol_condition_ * min_eig) return CmaesStatus::ConditionCov;

    if (tol_no_effect_) {
      const int axis = iteration_ % n_;
      const Scalar step = Scalar(0.1) * sigma_ * D_[axis];
      bool no_effect = true;
      for (int i = 0; i < n_ && no_effect; ++i) no_effect = (mean_[i] + step * B_(i, axis) == mean_[i]);
      if (no_effect) return CmaesStatus::NoEffectAxis;
      for (int i = 0; i < n_; ++i)
        if (mean_[i] + Scalar(0.2) * sigma_ * std::sqrt(diag[i]) == mean_[i]) return CmaesStatus::NoEffectCoord;
    }
    if (tol_up_sigma_ > 0 && sigma_ / sigma0_ > tol_up_sigma_ * std::sqrt(max_eig / max_eig0_))
      return CmaesStatus::TolUpSigma;
    if (tol_fac_up_x_ > 0) {
      for (int i = 0; i < n_; ++i)
        if (sigma_ * std::sqrt(diag[i]) > tol_fac_up_x_ * sigma0_ * stds0_[i]) return CmaesStatus::TolFacUpX;
    }
    return CmaesStatus::Running;
  }

  int n_;
  CmaesParameters<Scalar> params_;
  SymmetricEigenSolver<Scalar, N> eigen_solver_;
  // options copied once (no Options object is kept: copying it would allocate)
  Scalar sigma0_ = 1, c_mean_ = 1, f_target_ = 0, tol_fun_ = 0, tol_hist_fun_ = 0, tol_x_ = 0;
  Scalar tol_condition_ = 0, tol_up_sigma_ = 0, tol_fac_up_x_ = 0, max_std_ = 0, max_eig0_ = 1;
  int tol_flat_fitness_ = 1, max_iterations_ = 0, stagnation_window_ = 0, hist_len_ = 0;
  bool tol_no_effect_ = true;
  bool identity_map_ = true;  // no bounded or periodic coordinate
  std::uint64_t seed_ = 0, stream_ = 0;
  std::int64_t max_evaluations_ = 0;
  VecN stds0_, lower_, upper_, margin_lower_, margin_upper_;
  Eigen::Matrix<unsigned char, N, 1> kind_;
  // state
  Rng rng_;
  VecN mean_, p_sigma_, p_c_, D_, y_w_, work_, work2_, scaled_normal_, best_x_;
  MatN C_, B_;
  Scalar sigma_ = 1, best_f_ = 0;
  Population population_, steps_;
  VecX<Scalar> fitness_;
  std::vector<Scalar> sorted_f_, hist_best_, stag_best_, stag_median_;
  std::vector<char> is_nan_;
  std::vector<int> order_;
  int iteration_ = 0, last_eigen_iteration_ = 0, flat_iterations_ = 0, hist_count_ = 0, stag_count_ = 0;
  std::int64_t evaluations_ = 0, nan_evaluations_ = 0;
  bool asked_ = false, eigen_failed_ = false;
  CmaesStatus status_ = CmaesStatus::Running;
};

namespace detail {

/// Runs one CMA-ES instance to termination, evaluating each population on `pool` (or serially).
template <class Scalar, int N, class F>
void cmaes_run(Cmaes<Scalar, N>& es, F& f, ThreadPool* pool, const ProgressCallback& progress,
               std::vector<Vec<Scalar, N>>& candidates) {
  const auto lambda = static_cast<std::size_t>(es.lambda());
  candidates.resize(lambda, Vec<Scalar, N>::Zero(es.dimension()));
  while (es.status() == CmaesStatus::Running) {
    const auto& X = es.ask();
    auto& fit = es.fitness();
    parallel_for(pool, lambda, [&](std::size_t k) {
      Vec<Scalar, N>& x = candidates[k];
      x = X.col(static_cast<Eigen::Index>(k));
      fit[static_cast<Eigen::Index>(k)] = static_cast<Scalar>(f(static_cast<const Vec<Scalar, N>&>(x)));
    });
    es.tell(fit);
    if (progress) {
      ProgressEvent event;
      event.stage = "cmaes";
      event.done = es.iteration();
      event.total = es.max_iterations();
      event.best = static_cast<double>(es.best_f());
      progress(event);
    }
  }
}

}  // namespace detail

/// Minimizes f from x0 with CMA-ES (and the restarts of options.restarts), evaluating each
/// population on `pool` when given. Results are bit-identical with and without a pool, for any
/// thread count, as long as f is a pure function of its argument.
///
/// @param f any callable `Scalar(const Vec<Scalar, N>&)` (a lambda, a functor; no std::function
///          needed). With a pool it is called concurrently and must be thread-safe.
/// @param x0 start point, size n (N fixed, or the size of x0 for N = Eigen::Dynamic).
/// @return the best point seen over all runs, in user space.
/// @throws InvalidArgument for bad options or x0 (naming the field), before any evaluation.
/// Allocation: the run's buffers at the start of each run; none per iteration for fixed N.
/// Complexity: per iteration O(λ n²) plus λ calls of f.
template <class Scalar, int N, class F>
CmaesResult<Scalar, N> cmaes_minimize(F&& f, const Vec<Scalar, N>& x0, const CmaesOptions<Scalar>& options,
                                      ThreadPool* pool) {
  CmaesResult<Scalar, N> result;
  detail::CmaesRunSetup<Scalar> run{options.lambda, options.sigma0, 0, options.max_evaluations};
  Cmaes<Scalar, N> first(x0, options, run);
  const int lambda0 = first.lambda();
  std::vector<Vec<Scalar, N>> candidates;
  Rng restart_rng(options.seed, 0x5eed5eedULL);
  Vec<Scalar, N> start = x0;
  std::int64_t large_evaluations = 0, small_evaluations = 0, last_large_evaluations = 0;
  int large_lambda = lambda0;

  auto absorb = [&](const Cmaes<Scalar, N>& es) {
    result.evaluations += es.evaluations();
    result.nan_evaluations += es.nan_evaluations();
    result.iterations += es.iteration();
    if (!std::isnan(es.best_f()) && (std::isnan(result.f) || es.best_f() < result.f)) {
      result.f = es.best_f();
      result.x = es.best_x();
    }
    result.mean = es.user_mean();
    result.sigma = es.sigma();
    result.status = es.status();
  };

  detail::cmaes_run(first, f, pool, options.progress, candidates);
  absorb(first);
  large_evaluations = last_large_evaluations = first.evaluations();
  if (std::isnan(result.f)) result.x = first.best_x();

  for (int r = 1; r <= options.max_restarts && options.restarts != CmaesRestarts::None; ++r) {
    if (result.status == CmaesStatus::FTarget) break;
    const std::int64_t remaining = options.max_evaluations - result.evaluations;
    if (remaining <= 0) break;
    bool small = false;
    run.stream = static_cast<std::uint64_t>(r);
    run.max_evaluations = remaining;
    if (options.restarts == CmaesRestarts::Bipop && small_evaluations < large_evaluations) {
      // Small regime: λ_s = ⌊λ0 (λ_l / (2 λ0))^{U²}⌋, σ_s = σ0 · 10^{−2U}, budget ≤ half the last large run.
      small = true;
      const double u = restart_rng.uniform();
      const double ratio = 0.5 * large_lambda / lambda0;
      run.lambda = std::max(2, static_cast<int>(std::floor(lambda0 * std::pow(ratio, u * u))));
      run.sigma0 =
          static_cast<Scalar>(static_cast<double>(options.sigma0) * std::pow(10.0, -2.0 * restart_rng.uniform()));
      run.max_evaluations = std::max<std::int64_t>(1, std::min(remaining, last_large_evaluations / 2));
    } else {
      large_lambda *= options.popsize_factor;
      run.lambda = large_lambda;
      run.sigma0 = options.sigma0;
    }
    if (options.restart_from_random_x0) {
      for (Eigen::Index i = 0; i < start.size(); ++i)
        start[i] = static_cast<Scalar>(
            restart_rng.uniform(static_cast<double>(options.lower[i]), static_cast<double>(options.upper[i])));
    }
    Cmaes<Scalar, N> es(start, options, run);
    detail::cmaes_run(es, f, pool, options.progress, candidates);
    absorb(es);
    ++result.restarts;
    if (small) {
      small_evaluations += es.evaluations();
    } else {
      large_evaluations += es.evaluations();
      last_large_evaluations = es.evaluations();
    }
  }
  return result;
}

/// Serial convenience form: cmaes_minimize(f, x0, options, nullptr).
template <class Scalar, int N, class F>
CmaesResult<Scalar, N> cmaes_minimize(F&& f, const Vec<Scalar, N>& x0, const CmaesOptions<Scalar>& options) {
  return cmaes_minimize<Scalar, N>(std::forward<F>(f), x0, options, nullptr);
}

}  // namespace toorad
