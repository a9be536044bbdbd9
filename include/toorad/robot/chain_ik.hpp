#pragma once
/// @file
/// Inverse kinematics for any 6- or 7-joint arm of a RobotChain: every distinct solution within the
/// limits that puts the tool frame at a pose, each verified by forward kinematics.
///
/// Method: the chain's last 6 or 7 movable joints are the arm; joints before them (a lift, the
/// PR2's torso) are held at given values. A 7-joint arm has one redundant joint, the free joint
/// (by default the arm's third, an upper-arm roll as on the PR2, the Panda and the Gen3), which is
/// swept over its range at a fixed step, as TOORAD's IKFast swept the PR2's upper-arm roll; the 6
/// other joints are then solved by damped Newton iterations (Levenberg–Marquardt on the pose error:
/// position difference and the rotation vector of R_target·Rᵀ, in the base frame, with the
/// geometric Jacobian), with limited joints clamped to their limits after every step. Each sweep
/// value starts from the solutions of its neighbour (continuation), from the caller's reference
/// configuration at the first value, and from a fixed set of random starts drawn once from
/// `ChainIkOptions::seed`. A joint at a limit that a step would push outward leaves that step
/// (projected steps). solve_chain_ik_near answers with one solution near a start instead, stepping
/// the whole arm. Deterministic: fixed seeds, fixed iteration budgets, no wall clock.
/// Continuous joints are reported in (−π, π].

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// How ChainIk searches.
struct ChainIkOptions {
  /// Leading joints held at the reference configuration's values (not solved); −1: all but the
  /// last 7 (a chain of 6 or 7 joints holds none).
  int held_joints = -1;
  /// The swept joint of a 7-joint arm, as an index into the chain; −1: the arm's third joint.
  int free_joint = -1;
  /// Sweep step of the free joint [rad]: values lower, lower + step, … ≤ upper (a continuous joint:
  /// −π, −π + step, … < π).
  double free_step_rad = 0.1;
  /// Random starts drawn once: solve_chain_ik_near tries them in turn until one converges.
  int random_starts = 32;
  /// The first this many random starts are tried at every sweep value of solve_chain_ik (besides
  /// the continuation seeds); ≤ random_starts. A 6-joint arm, which has no sweep, tries them all.
  int sweep_starts = 6;
  /// Newton iterations per start.
  int max_iterations = 30;
  /// A start has converged when its position error [m] and rotation error [rad] are both below this.
  double tolerance = 1e-11;
  /// Solutions closer than this in every joint [rad or m] (continuous joints modulo 2π) are one.
  double distinct = 1e-4;
  /// At most this many solutions are kept (ChainIkStatus::Truncated beyond).
  int capacity = 1024;
  /// Seed of the random starts.
  std::uint64_t seed = 1;
};

/// Outcome of a ChainIk call.
enum class ChainIkStatus {
  Ok,            ///< every solution found is in the data
  Truncated,     ///< the capacity (or the caller's limit) was reached: the search stopped there
  InvalidInput,  ///< non-finite or non-rigid pose, or a held joint outside its limits
};

/// "ok" / "truncated" / "invalid_input".
constexpr const char* to_string(ChainIkStatus s) noexcept {
  switch (s) {
    case ChainIkStatus::Ok:
      return "ok";
    case ChainIkStatus::Truncated:
      return "truncated";
    case ChainIkStatus::InvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

/// The IK model of a chain and a limit set, validated at construction.
class ChainIk {
 public:
  /// @throws InvalidArgument naming the chain and the option: fewer than 6 or more than 7 solved
  ///         joints, a free joint outside the arm, a limit vector of the wrong size, a step not in
  ///         [1e-4, π], a budget below 1, a tolerance not finite and > 0.
  ChainIk(const RobotChain<double>& chain, const ChainLimits<double>& limits, const ChainIkOptions& options = {})
      : chain_(chain), limits_(limits), options_(options) {
    const int n = chain_.size();
    const std::string what = "ChainIk of robot '" + chain_.name() + "'";
    TOORAD_CHECK(limits_.lower.size() == n && limits_.upper.size() == n, what, ": limits have ", limits_.lower.size(),
                 " entries for ", n, " joints");
    held_ = options_.held_joints >= 0 ? options_.held_joints : std::max(0, n - 7);
    const int arm = n - held_;
    TOORAD_CHECK(options_.held_joints >= -1 && held_ <= n && (arm == 6 || arm == 7), what,
                 ": ChainIkOptions.held_joints = ", options_.held_joints, " leaves ", arm,
                 " joints to solve; the IK solves an arm of 6 or 7");
    free_ = -1;
    if (arm == 7) {
      free_ = options_.free_joint >= 0 ? options_.free_joint : held_ + 2;
      TOORAD_CHECK(free_ >= held_ && free_ < n, what, ": ChainIkOptions.free_joint = ", options_.free_joint,
                   ": must be one of the arm's joints ", held_, "..", n - 1);
    }
    TOORAD_CHECK(
        std::isfinite(options_.free_step_rad) && options_.free_step_rad >= 1e-4 && options_.free_step_rad <= kPi, what,
        ": ChainIkOptions.free_step_rad = ", options_.free_step_rad, ": must be in [1e-4, pi]");
    TOORAD_CHECK(options_.random_starts >= 0 && options_.random_starts <= 1000, what,
                 ": ChainIkOptions.random_starts = ", options_.random_starts, ": must be in [0, 1000]");
    TOORAD_CHECK(options_.sweep_starts >= 0 && options_.sweep_starts <= options_.random_starts, what,
                 ": ChainIkOptions.sweep_starts = ", options_.sweep_starts,
                 ": must be in [0, random_starts = ", options_.random_starts, "]");
    TOORAD_CHECK(options_.max_iterations >= 1 && options_.max_iterations <= 10000, what,
                 ": ChainIkOptions.max_iterations = ", options_.max_iterations, ": must be in [1, 10000]");
    TOORAD_CHECK(std::isfinite(options_.tolerance) && options_.tolerance > 0 && options_.tolerance < 1e-3, what,
                 ": ChainIkOptions.tolerance = ", options_.tolerance, ": must be in (0, 1e-3)");
    TOORAD_CHECK(std::isfinite(options_.distinct) && options_.distinct > 0, what,
                 ": ChainIkOptions.distinct = ", options_.distinct, ": must be finite and > 0");
    TOORAD_CHECK(options_.capacity >= 1 && options_.capacity <= 1 << 20, what,
                 ": ChainIkOptions.capacity = ", options_.capacity, ": must be in [1, 1048576]");
    for (int i = held_; i < n; ++i) {
      TOORAD_CHECK(limits_.lower[i] <= limits_.upper[i], what, ": joint '", chain_.description(i).name, "' limits [",
                   limits_.lower[i], ", ", limits_.upper[i], "] are not ordered");
      if (i != free_) solved_[static_cast<std::size_t>(solved_count_++)] = i;
      arm_[static_cast<std::size_t>(arm_size_++)] = i;
    }
    // The sweep values of the free joint.
    if (free_ >= 0) {
      const bool unlimited = !std::isfinite(limits_.lower[free_]) || !std::isfinite(limits_.upper[free_]);
      const double lo = unlimited ? -kPi : limits_.lower[free_];
      const double hi = unlimited ? kPi : limits_.upper[free_];
      for (int k = 0;; ++k) {
        const double v = lo + k * options_.free_step_rad;
        if (unlimited ? v >= hi - 1e-12 : v > hi + 1e-12) break;
        sweep_.push_back(std::min(v, hi));
      }
    } else {
      sweep_.push_back(0);
    }
    // Random starts of the solved joints, uniform within the limits ([−π, π] for continuous).
    Rng rng(options_.seed, 0x6368616e);  // "chan"
    starts_.resize(static_cast<std::size_t>(options_.random_starts));
    for (ChainConfig<double>& q : starts_) {
      q.setZero(n);
      for (int i = held_; i < n; ++i) {
        const bool unlimited = !std::isfinite(limits_.lower[i]) || !std::isfinite(limits_.upper[i]);
        q[i] = unlimited ? rng.uniform(-kPi, kPi) : rng.uniform(limits_.lower[i], limits_.upper[i]);
      }
    }
  }

  const RobotChain<double>& chain() const noexcept { return chain_; }
  const ChainLimits<double>& limits() const noexcept { return limits_; }
  const ChainIkOptions& options() const noexcept { return options_; }
  /// Number of leading held joints.
  int held_joints() const noexcept { return held_; }
  /// The swept joint, or −1 for a 6-joint arm.
  int free_joint() const noexcept { return free_; }
  /// The free joint's sweep values [rad] (one value, unused, for a 6-joint arm).
  const std::vector<double>& sweep() const noexcept { return sweep_; }
  /// The random starts (all n joints; held entries 0).
  const std::vector<ChainConfig<double>>& starts() const noexcept { return starts_; }
  /// The 6 joints a sweep value solves (the arm without its free joint), as chain indices.
  const int* solved_joints() const noexcept { return solved_.data(); }
  /// The arm's joints (6 or 7), as chain indices.
  const int* arm_joints() const noexcept { return arm_.data(); }
  int arm_size() const noexcept { return arm_size_; }

 private:
  RobotChain<double> chain_;
  ChainLimits<double> limits_;
  ChainIkOptions options_;
  int held_ = 0;
  int free_ = -1;
  std::array<int, 6> solved_{};
  int solved_count_ = 0;
  std::array<int, 7> arm_{};
  int arm_size_ = 0;
  std::vector<double> sweep_;
  std::vector<ChainConfig<double>> starts_;
};

/// Workspace and result of ChainIk calls: sized once for a ChainIk, then calls allocate nothing.
struct ChainIkData {
  explicit ChainIkData(const ChainIk& ik)
      : frames(ik.chain()), solutions(static_cast<std::size_t>(ik.options().capacity)) {
    for (ChainConfig<double>& q : solutions) q.setZero(ik.chain().size());
  }

  RobotChainData<double> frames;               ///< link frames of the last forward kinematics
  std::vector<ChainConfig<double>> solutions;  ///< solutions [0, count) of the last call
  int count = 0;
  int iterations = 0;  ///< Newton iterations of the last call (a measure of its work)
  ChainIkStatus status = ChainIkStatus::Ok;

  const ChainConfig<double>& operator[](int i) const noexcept { return solutions[static_cast<std::size_t>(i)]; }
  int size() const noexcept { return count; }
};

namespace detail {

/// Position and rotation error of the tool at data.frames against X_BT [m, rad], and the 6-vector
/// (p_target − p, rotation vector of R_target·Rᵀ) in the base frame.
inline void chain_pose_error(const RobotChainData<double>& frames, const Iso3<double>& X_BT, Vec<double, 6>& e,
                             double& position_error, double& rotation_error) noexcept {
  e.head<3>() = X_BT.translation() - frames.p_BT;
  const Eigen::AngleAxisd rotation(Mat<double, 3, 3>(X_BT.linear() * frames.R_BT.transpose()));
  e.tail<3>() = rotation.angle() * rotation.axis();
  position_error = e.head<3>().norm();
  rotation_error = std::fabs(rotation.angle());
}

/// Damped Newton iterations from q (in place) on joints columns[0, M); true when converged within
/// the limits. M = 6: the sweep's square system; M = 7: the whole arm (minimum-norm steps).
template <int M>
bool chain_ik_newton(const ChainIk& ik, ChainIkData& data, const Iso3<double>& X_BT, const int* columns,
                     ChainConfig<double>& q) noexcept {
  const RobotChain<double>& chain = ik.chain();
  const ChainLimits<double>& limits = ik.limits();
  const double tolerance = ik.options().tolerance;
  ChainJacobian<double> J;
  Mat<double, 6, M> J6;
  Mat<double, 6, 6> A;
  Vec<double, 6> e, e_trial;
  double lambda = 1e-6;
  for (int k = 0; k < M; ++k)
    q[columns[k]] = std::clamp(q[columns[k]], limits.lower[columns[k]], limits.upper[columns[k]]);
  forward_kinematics(chain, data.frames, q);
  double position_error = 0, rotation_error = 0;
  chain_pose_error(data.frames, X_BT, e, position_error, rotation_error);
  double cost = e.squaredNorm();
  for (int it = 0; it < ik.options().max_iterations; ++it) {
    if (position_error < tolerance && rotation_error < tolerance) return true;
    ++data.iterations;
    geometric_jacobian(chain, data.frames, J);
    for (int k = 0; k < M; ++k) J6.col(k) = J.col(columns[k]);
    // A joint at a limit that the step would push further out is taken out of the step (its column
    // zeroed) and the step solved again: projected steps, which clamping alone would stall on.
    Vec<double, M> dq;
    for (int pass = 0; pass < M; ++pass) {
      A.noalias() = J6 * J6.transpose();
      A.diagonal().array() += lambda;
      dq.noalias() = J6.transpose() * A.ldlt().solve(e);
      bool blocked = false;
      for (int k = 0; k < M; ++k) {
        const int i = columns[k];
        if ((q[i] <= limits.lower[i] && dq[k] < 0) || (q[i] >= limits.upper[i] && dq[k] > 0)) {
          J6.col(k).setZero();
          blocked = true;
        }
      }
      if (!blocked) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) {
      dq.setZero();  // a singular solve: no step, so the damping grows
    } else if (largest > 0.5) {
      dq *= 0.5 / largest;  // at most 0.5 rad (or m) per joint and step
    }
    ChainConfig<double> trial = q;
    for (int k = 0; k < M; ++k) {
      const int i = columns[k];
      trial[i] = std::clamp(trial[i] + dq[k], limits.lower[i], limits.upper[i]);
    }
    forward_kinematics(chain, data.frames, trial);
    double trial_position = 0, trial_rotation = 0;
    chain_pose_error(data.frames, X_BT, e_trial, trial_position, trial_rotation);
    const double trial_cost = e_trial.squaredNorm();
    if (trial_cost < cost) {
      q = trial;
      e = e_trial;
      cost = trial_cost;
      position_error = trial_position;
      rotation_error = trial_rotation;
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10;
      if (lambda > 1e3) return false;  // no step lowers the error: a local minimum or a limit
      forward_kinematics(chain, data.frames, q);
    }
  }
  return position_error < tolerance && rotation_error < tolerance;
}

inline double wrapped_pi(double a) noexcept {
  a = std::remainder(a, 2 * kPi);  // [−π, π]
  return a <= -kPi ? a + 2 * kPi : a;
}

/// Stores q (continuous joints wrapped) unless a stored solution in [first, count) equals it.
inline void chain_ik_keep(const ChainIk& ik, ChainIkData& data, int first, ChainConfig<double> q) noexcept {
  const RobotChain<double>& chain = ik.chain();
  for (int i = 0; i < chain.size(); ++i)
    if (chain.description(i).continuous) q[i] = wrapped_pi(q[i]);
  for (int s = first; s < data.count; ++s) {
    double largest = 0;
    for (int i = 0; i < chain.size(); ++i) {
      const double d = q[i] - data[s][i];
      largest = std::max(largest, std::fabs(chain.description(i).continuous ? wrapped_pi(d) : d));
    }
    if (largest < ik.options().distinct) return;
  }
  data.solutions[static_cast<std::size_t>(data.count++)] = q;
}

/// A rigid, finite pose and a finite reference of n entries whose held joints are within limits.
inline bool chain_ik_input_ok(const ChainIk& ik, const Iso3<double>& X_BT, const ChainConfig<double>& q_ref) noexcept {
  const bool rigid = X_BT.matrix().allFinite() && (X_BT.linear().transpose() * X_BT.linear()).isIdentity(1e-9) &&
                     X_BT.linear().determinant() > 0;
  bool ok = rigid && q_ref.size() == ik.chain().size() && q_ref.allFinite();
  for (int i = 0; ok && i < ik.held_joints(); ++i)
    ok = q_ref[i] >= ik.limits().lower[i] && q_ref[i] <= ik.limits().upper[i];
  return ok;
}

}  // namespace detail

/// Every distinct solution within the limits for the tool pose X_BT (in the chain's base frame),
/// at most `max_solutions` (≤ capacity; 1: the first found, for a caller that needs one). q_ref
/// gives the held joints' values and the first start (n entries); the sweep begins at the free
/// value nearest q_ref's and walks up, then down. Solutions are in data[0, data.count).
/// @return data.count; data.status says Truncated (the limit was reached) or InvalidInput.
/// Allocation: none. Complexity: sweep values × (continuation seeds + random starts) ×
/// ≤ max_iterations Newton steps of O(n) forward kinematics and a 6 × 6 solve.
inline int solve_chain_ik(const ChainIk& ik, ChainIkData& data, const Iso3<double>& X_BT,
                          const ChainConfig<double>& q_ref, int max_solutions = -1) noexcept {
  data.count = 0;
  data.iterations = 0;
  data.status = ChainIkStatus::Ok;
  const RobotChain<double>& chain = ik.chain();
  const int limit = max_solutions < 0 ? ik.options().capacity : std::min(max_solutions, ik.options().capacity);
  if (!detail::chain_ik_input_ok(ik, X_BT, q_ref) || limit < 1) {
    data.status = ChainIkStatus::InvalidInput;
    return 0;
  }
  const std::vector<double>& sweep = ik.sweep();
  const int values = static_cast<int>(sweep.size());
  const int free = ik.free_joint();
  int k0 = 0;
  if (free >= 0) {
    const double v = chain.description(free).continuous ? detail::wrapped_pi(q_ref[free]) : q_ref[free];
    for (int k = 1; k < values; ++k)
      if (std::fabs(sweep[static_cast<std::size_t>(k)] - v) < std::fabs(sweep[static_cast<std::size_t>(k0)] - v))
        k0 = k;
  }

  // Solutions of sweep value k0 seed both directions; each later value is seeded by its neighbour's.
  int k0_first = 0, k0_end = 0;
  auto solve_at = [&](int k, int seed_first, int seed_end) noexcept {
    const int first = data.count;
    auto try_from = [&](ChainConfig<double> q) noexcept {
      if (data.count >= limit) return;
      for (int i = 0; i < ik.held_joints(); ++i) q[i] = q_ref[i];
      if (free >= 0) q[free] = sweep[static_cast<std::size_t>(k)];
      if (detail::chain_ik_newton<6>(ik, data, X_BT, ik.solved_joints(), q)) detail::chain_ik_keep(ik, data, first, q);
    };
    for (int s = seed_first; s < seed_end; ++s) try_from(data[s]);
    if (k == k0) try_from(q_ref);
    // A 6-joint arm has one "sweep value": it gets every random start.
    const int starts = free >= 0 ? ik.options().sweep_starts : ik.options().random_starts;
    for (int r = 0; r < starts; ++r) try_from(ik.starts()[static_cast<std::size_t>(r)]);
    return first;
  };
  k0_first = solve_at(k0, 0, 0);
  k0_end = data.count;
  int seed_first = k0_first, seed_end = k0_end;
  for (int k = k0 + 1; k < values && data.count < limit; ++k) {
    seed_first = solve_at(k, seed_first, seed_end);
    seed_end = data.count;
  }
  seed_first = k0_first;
  seed_end = k0_end;
  for (int k = k0 - 1; k >= 0 && data.count < limit; --k) {
    seed_first = solve_at(k, seed_first, seed_end);
    seed_end = data.count;
  }
  if (data.count >= limit) data.status = ChainIkStatus::Truncated;
  return data.count;
}

/// The solution near q_start with a 7-joint arm's free joint held at `free_value` (a 6-joint arm:
/// all six joints solved, free_value unused): damped Newton steps of the six other joints from
/// q_start's values. For a controller that resolves the redundancy itself, value by value, and
/// stays on the branch it is on; solve_chain_ik gives every branch.
/// @return 1 with the solution in data[0], or 0 (also for a free value outside its limits, with
///         data.status InvalidInput, as for a bad pose or reference).
/// Allocation: none. Complexity: ≤ max_iterations Newton steps.
inline int solve_chain_ik_at(const ChainIk& ik, ChainIkData& data, const Iso3<double>& X_BT,
                             const ChainConfig<double>& q_start, double free_value) noexcept {
  data.count = 0;
  data.iterations = 0;
  data.status = ChainIkStatus::Ok;
  const int free = ik.free_joint();
  if (!detail::chain_ik_input_ok(ik, X_BT, q_start) ||
      (free >= 0 && !(free_value >= ik.limits().lower[free] && free_value <= ik.limits().upper[free]))) {
    data.status = ChainIkStatus::InvalidInput;
    return 0;
  }
  ChainConfig<double> q = q_start;
  bool converged = false;
  if (free >= 0) {
    q[free] = ik.chain().description(free).continuous ? detail::wrapped_pi(free_value) : free_value;
    converged = detail::chain_ik_newton<6>(ik, data, X_BT, ik.solved_joints(), q);
  } else {
    converged = detail::chain_ik_newton<6>(ik, data, X_BT, ik.arm_joints(), q);
  }
  if (converged) detail::chain_ik_keep(ik, data, 0, q);
  return data.count;
}

/// One solution within the limits for X_BT, near q_start: damped Newton steps of the whole arm
/// (minimum-norm for a 7-joint arm, so the redundancy stays close to q_start) from q_start, then
/// from the random starts until one converges. q_start holds the held joints' values (n entries).
/// For tracking a moving pose and for a quick reachability answer; solve_chain_ik gives all.
/// @return 1 with the solution in data[0], or 0; data.status InvalidInput as solve_chain_ik.
/// Allocation: none. Complexity: ≤ (1 + random starts) × max_iterations Newton steps.
inline int solve_chain_ik_near(const ChainIk& ik, ChainIkData& data, const Iso3<double>& X_BT,
                               const ChainConfig<double>& q_start) noexcept {
  data.count = 0;
  data.iterations = 0;
  data.status = ChainIkStatus::Ok;
  if (!detail::chain_ik_input_ok(ik, X_BT, q_start)) {
    data.status = ChainIkStatus::InvalidInput;
    return 0;
  }
  auto try_from = [&](ChainConfig<double> q) noexcept {
    for (int i = 0; i < ik.held_joints(); ++i) q[i] = q_start[i];
    const bool converged = ik.arm_size() == 7 ? detail::chain_ik_newton<7>(ik, data, X_BT, ik.arm_joints(), q)
                                              : detail::chain_ik_newton<6>(ik, data, X_BT, ik.arm_joints(), q);
    if (converged) detail::chain_ik_keep(ik, data, 0, q);
    return converged;
  };
  if (try_from(q_start)) return 1;
  for (const ChainConfig<double>& start : ik.starts())
    if (try_from(start)) return 1;
  return 0;
}

}  // namespace toorad
