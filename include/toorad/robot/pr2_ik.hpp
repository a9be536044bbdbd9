#pragma once
/// @file
/// Closed-form inverse kinematics of the PR2 right arm: every solution of the 7 arm joints within
/// the model's limits that puts r_gripper_tool_frame at a pose, with one redundant joint swept.
///
/// With the upper-arm roll q3 fixed (the default free joint, as TOORAD's IKFast used it) the arm
/// solves in closed form (docs/robot.md): the wrist centre w = p − d·R·e_x fixes one
/// quadratic in cos(q4); each root gives q4 = ±acos, then the lift q2 from a 2×2 linear system, the
/// pan q1 from two atan2, and the spherical wrist (q5, q6, q7) from an X-Y-X Euler split of
/// M = (Rz(q1)·Ry(q2)·Rx(q3)·Ry(q4))ᵀ·R — at most 8 solutions per free value. With the pan q1
/// fixed instead, the law of cosines gives cos(q4), then q3 = asin(·) (two branches), q2 and the
/// wrist — again at most 8.
///
/// Singular cases: wrist straight (sin q6 = 0: only q5 + q7 is determined; q5 = 0 is returned),
/// elbow stretched (the quadratic's double root, or sin q4 = 0 in the free-pan form: the roll is
/// then free and the value closest to 0 within limits is used), wrist centre on the pan axis (the
/// pan is free: the value closest to 0 within limits is used). Continuous joints (forearm and wrist
/// roll) are returned in (−π, π]; other joints are shifted by 2π when that brings them into their
/// limits. Every returned solution is verified by forward kinematics to 1e-9 m and 1e-9 rad;
/// candidates that miss (only next to singularities) are counted in `rejected`.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>

#include "toorad/core/constants.hpp"
#include "toorad/core/fast_atan2.hpp"
#include "toorad/core/sincos.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/serial_chain.hpp"

namespace toorad {

/// Outcome of an IK call.
enum class Pr2IkStatus {
  Ok,            ///< every solution found is in `out`
  Truncated,     ///< more solutions than Pr2IkSolutions::kCapacity: the first kCapacity are kept
  InvalidInput,  ///< non-finite or non-rigid pose, torso outside its limits, or a bad free step
};

/// "ok" / "truncated" / "invalid_input".
constexpr const char* to_string(Pr2IkStatus s) noexcept {
  switch (s) {
    case Pr2IkStatus::Ok:
      return "ok";
    case Pr2IkStatus::Truncated:
      return "truncated";
    case Pr2IkStatus::InvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

/// The redundant joint an IK call sweeps (or fixes).
enum class Pr2FreeJoint { UpperArmRoll, ShoulderPan };

/// Fixed-capacity set of arm solutions (q1…q7 = pan, lift, upper-arm roll, elbow flex, forearm
/// roll, wrist flex, wrist roll) [rad]. Large (≈ 57 KB): keep one per goal in a workspace.
template <class Scalar>
struct Pr2IkSolutions {
  static constexpr int kCapacity = 1024;
  using ArmJoints = Vec<Scalar, 7>;

  int size() const noexcept { return count; }
  bool empty() const noexcept { return count == 0; }
  const ArmJoints& operator[](int i) const noexcept { return q[static_cast<std::size_t>(i)]; }
  void clear() noexcept {
    count = 0;
    rejected = 0;
    status = Pr2IkStatus::Ok;
  }

  std::array<ArmJoints, kCapacity> q{};
  int count = 0;
  int rejected = 0;  ///< candidates dropped by the forward-kinematics verification
  Pr2IkStatus status = Pr2IkStatus::Ok;
};

/// The 8-joint configuration (torso, arm) of an arm solution.
template <class Scalar>
Vec<Scalar, 8> pr2_full_config(Scalar torso, const Vec<Scalar, 7>& arm) noexcept {
  Vec<Scalar, 8> q;
  q << torso, arm;
  return q;
}

namespace detail {

/// Brings angle q into [lo, hi] by ±2π if possible (tolerance 1e-12).
template <class Scalar>
bool pr2_fit_limit(Scalar& q, Scalar lo, Scalar hi) noexcept {
  constexpr Scalar kTol = Scalar(1e-12);
  const Scalar two_pi = Scalar(2 * kPi);
  for (Scalar candidate : {q, q - two_pi, q + two_pi}) {
    if (candidate >= lo - kTol && candidate <= hi + kTol) {
      q = std::clamp(candidate, lo, hi);
      return true;
    }
  }
  return false;
}

/// (−π, π].
template <class Scalar>
Scalar pr2_wrap(Scalar q) noexcept {
  const Scalar pi = Scalar(kPi);
  q = std::remainder(q, 2 * pi);
  return q <= -pi ? q + 2 * pi : q;
}

/// The value closest to 0 within [lo, hi] (for a free, undetermined joint).
template <class Scalar>
Scalar pr2_default_in(Scalar lo, Scalar hi) noexcept {
  return std::clamp(Scalar(0), lo, hi);
}

/// √(x² + y²) without std::hypot's scaling (an out-of-line call): the IK's arguments are rotation
/// entries and lengths of order 1 m, whose squares cannot overflow. Norms that underflow to 0 are
/// either tested against 1e-12 by the caller or give NaN cosines that the verification rejects.
template <class Scalar>
Scalar pr2_norm(Scalar x, Scalar y) noexcept {
  return std::sqrt(x * x + y * y);
}

/// Context of one IK call: the target in the shoulder-pan frame and the limits.
template <class Scalar>
struct Pr2IkProblem {
  const Pr2Model<Scalar>* model = nullptr;
  Mat<Scalar, 3, 3> R;  ///< target orientation (pan frame ∥ base_footprint)
  Vec<Scalar, 3> w;     ///< wrist centre relative to the pan joint
  Scalar torso = 0;
  Iso3<Scalar> X_BT;  ///< the target, for verification
  Vec<Scalar, 8> lo, hi;
  /// Called with each stored solution's index and verified link frames, if set.
  void (*visit)(void*, int, const SerialChainData<Scalar, 8>&) noexcept = nullptr;
  void* visit_context = nullptr;
};

/// Verifies one full solution by forward kinematics (from the cosines and sines the solver used,
/// so no trigonometry) and stores it.
template <class Scalar>
void pr2_push(const Pr2IkProblem<Scalar>& pb, const Vec<Scalar, 7>& arm, const Vec<Scalar, 7>& c,
              const Vec<Scalar, 7>& s, Pr2IkSolutions<Scalar>& out) noexcept {
  SerialChainData<Scalar, 8> data;
  Vec<Scalar, 8> c8, s8;
  c8 << 1, c;
  s8 << 0, s;
  pr2_forward_kinematics(*pb.model, data, pr2_full_config(pb.torso, arm), c8, s8);
  const Scalar position_error = (data.p_BT - pb.X_BT.translation()).norm();
  const Scalar rotation_error = (data.R_BT - pb.X_BT.linear()).cwiseAbs().maxCoeff();
  if (!(position_error <= Scalar(1e-9) && rotation_error <= Scalar(1e-9))) {
    ++out.rejected;
    return;
  }
  if (out.count >= Pr2IkSolutions<Scalar>::kCapacity) {
    out.status = Pr2IkStatus::Truncated;
    return;
  }
  out.q[static_cast<std::size_t>(out.count++)] = arm;
  if (pb.visit) pb.visit(pb.visit_context, out.count - 1, data);
}

/// Given q1…q4, splits the wrist and stores every solution within limits.
/// Angles come with their cosines and sines (c_i, s_i), so that no trigonometry is repeated.
template <class Scalar>
void pr2_solve_wrist(const Pr2IkProblem<Scalar>& pb, const Vec<Scalar, 4>& q, const Vec<Scalar, 4>& c,
                     const Vec<Scalar, 4>& s, Pr2IkSolutions<Scalar>& out) noexcept {
  Mat<Scalar, 3, 3> R04;
  R04 << c[0], -s[0], 0, s[0], c[0], 0, 0, 0, 1;  // Rz(q1)
  rotate_columns(R04, 1, c[1], s[1]);
  rotate_columns(R04, 0, c[2], s[2]);
  rotate_columns(R04, 1, c[3], s[3]);
  const Mat<Scalar, 3, 3> M = R04.transpose() * pb.R;
  const Scalar s6_abs = pr2_norm(M(0, 1), M(0, 2));
  Vec<Scalar, 7> arm, ca, sa;
  arm << q[0], q[1], q[2], q[3], 0, 0, 0;
  ca << c[0], c[1], c[2], c[3], 1, 1, 1;
  sa << s[0], s[1], s[2], s[3], 0, 0, 0;
  if (s6_abs < Scalar(1e-12)) {  // wrist straight (q6 = 0) or folded back (q6 = π): only q7 ∓ q5 is known
    Scalar q6 = M(0, 0) > 0 ? Scalar(0) : Scalar(kPi);
    if (!pr2_fit_limit(q6, pb.lo[6], pb.hi[6])) return;
    arm[4] = 0;  // forearm roll
    arm[5] = q6;
    arm[6] = pr2_wrap(M(0, 0) > 0 ? fast_atan2(M(2, 1), M(1, 1)) : fast_atan2(-M(2, 1), M(1, 1)));
    for (int i = 5; i < 7; ++i) {
      ca[i] = std::cos(arm[i]);
      sa[i] = std::sin(arm[i]);
    }
    pr2_push(pb, arm, ca, sa, out);
    return;
  }
  for (Scalar sigma : {Scalar(1), Scalar(-1)}) {
    Scalar q6 = fast_atan2(sigma * s6_abs, M(0, 0));
    if (!pr2_fit_limit(q6, pb.lo[6], pb.hi[6])) continue;
    const Scalar n5 = pr2_norm(M(1, 0), M(2, 0));
    arm[4] = fast_atan2(sigma * M(1, 0), -sigma * M(2, 0));
    arm[5] = q6;
    arm[6] = fast_atan2(sigma * M(0, 1), sigma * M(0, 2));
    ca[4] = -sigma * M(2, 0) / n5;
    sa[4] = sigma * M(1, 0) / n5;
    ca[5] = M(0, 0);
    sa[5] = sigma * s6_abs;
    ca[6] = sigma * M(0, 2) / s6_abs;
    sa[6] = sigma * M(0, 1) / s6_abs;
    pr2_push(pb, arm, ca, sa, out);
  }
}

/// Given q3 and q4 (with their cosines and sines), solves lift and pan, then the wrist.
template <class Scalar>
void pr2_solve_lift_pan(const Pr2IkProblem<Scalar>& pb, Scalar q3, Scalar c3, Scalar s3, Scalar q4, Scalar c4,
                        Scalar s4, Pr2IkSolutions<Scalar>& out) noexcept {
  using M = Pr2Model<Scalar>;
  const Scalar a = M::kShoulderOffset, L1 = M::kUpperArm, L2 = M::kForearm;
  const Vec<Scalar, 3> u(L1 + L2 * c4, L2 * s3 * s4, -L2 * c3 * s4);
  const Scalar vx = (pb.w.squaredNorm() - a * a - u.squaredNorm()) / (2 * a);
  // (c2, s2) ∝ (u_x·v_x + u_z·w_z, u_z·v_x − u_x·w_z), with the positive factor 1/(u_x² + u_z²).
  const Scalar x2 = u.x() * vx + u.z() * pb.w.z(), y2 = u.z() * vx - u.x() * pb.w.z();
  Scalar q2 = fast_atan2(y2, x2);
  if (!pr2_fit_limit(q2, pb.lo[2], pb.hi[2])) return;
  const Scalar n2 = pr2_norm(x2, y2);
  const Scalar hx = a + vx, hy = u.y();
  const Scalar nw = pr2_norm(pb.w.x(), pb.w.y()), nh = pr2_norm(hx, hy);
  Scalar q1, c1, s1;
  if (nw < Scalar(1e-12) && nh < Scalar(1e-12)) {
    q1 = pr2_default_in(pb.lo[1], pb.hi[1]);  // wrist centre on the pan axis: the pan is free
    c1 = std::cos(q1);
    s1 = std::sin(q1);
  } else {
    // q1 = atan2(w_y, w_x) − atan2(h_y, h_x), as one atan2 of the angle difference's sine and cosine.
    const Scalar x1 = pb.w.x() * hx + pb.w.y() * hy, y1 = pb.w.y() * hx - pb.w.x() * hy;
    q1 = fast_atan2(y1, x1);
    if (!pr2_fit_limit(q1, pb.lo[1], pb.hi[1])) return;
    c1 = x1 / (nw * nh);
    s1 = y1 / (nw * nh);
  }
  pr2_solve_wrist(pb, Vec<Scalar, 4>(q1, q2, q3, q4), Vec<Scalar, 4>(c1, x2 / n2, c3, c4),
                  Vec<Scalar, 4>(s1, y2 / n2, s3, s4), out);
}

/// All solutions with the upper-arm roll fixed at q3 (assumed within limits).
template <class Scalar>
void pr2_ik_at_roll(const Pr2IkProblem<Scalar>& pb, Scalar q3, Pr2IkSolutions<Scalar>& out) noexcept {
  using M = Pr2Model<Scalar>;
  const Scalar a = M::kShoulderOffset, L1 = M::kUpperArm, L2 = M::kForearm;
  Scalar c3, s3;
  sincos(q3, s3, c3);
  const Scalar K = pb.w.squaredNorm() - a * a - L1 * L1 - L2 * L2;
  const Scalar A = (L1 * L2 / a) * (L1 * L2 / a) - L2 * L2 * s3 * s3;
  const Scalar B = -L1 * L2 * (K / (a * a) + 2);
  const Scalar C = K * K / (4 * a * a) - L1 * L1 - L2 * L2 * c3 * c3 + pb.w.z() * pb.w.z();
  Scalar disc = B * B - 4 * A * C;
  const Scalar disc_tol = Scalar(1e-12) * (B * B + std::abs(4 * A * C));
  if (disc < -disc_tol) return;
  disc = std::max(disc, Scalar(0));
  // Numerically stable roots (A > 0 always: (L1·L2/a)² ≈ 1.65 > L2² ≈ 0.10).
  const Scalar qq = -(B + std::copysign(std::sqrt(disc), B)) / 2;
  std::array<Scalar, 2> roots = {qq / A, qq != 0 ? C / qq : qq / A};
  const int root_count = disc == 0 ? 1 : 2;
  for (int r = 0; r < root_count; ++r) {
    const Scalar c4 = roots[static_cast<std::size_t>(r)];
    if (!(std::abs(c4) <= 1 + Scalar(1e-9))) continue;
    const Scalar q4_abs = std::acos(std::clamp(c4, Scalar(-1), Scalar(1)));
    for (Scalar sign : {Scalar(-1), Scalar(1)}) {
      if (sign > 0 && q4_abs == 0) break;  // the stretched elbow is one solution
      Scalar q4 = sign * q4_abs;
      if (!pr2_fit_limit(q4, pb.lo[4], pb.hi[4])) continue;
      const Scalar c4c = std::clamp(c4, Scalar(-1), Scalar(1));
      pr2_solve_lift_pan(pb, q3, c3, s3, q4, c4c, sign * std::sqrt(1 - c4c * c4c), out);
    }
  }
}

/// All solutions with the shoulder pan fixed at q1 (assumed within limits).
template <class Scalar>
void pr2_ik_at_pan(const Pr2IkProblem<Scalar>& pb, Scalar q1, Pr2IkSolutions<Scalar>& out) noexcept {
  using M = Pr2Model<Scalar>;
  const Scalar a = M::kShoulderOffset, L1 = M::kUpperArm, L2 = M::kForearm;
  const Scalar c1 = std::cos(q1), s1 = std::sin(q1);
  const Vec<Scalar, 3> d = pb.w - a * Vec<Scalar, 3>(c1, s1, 0);
  const Vec<Scalar, 3> r(c1 * d.x() + s1 * d.y(), -s1 * d.x() + c1 * d.y(), d.z());  // Rz(−q1)·d
  const Scalar c4 = (r.squaredNorm() - L1 * L1 - L2 * L2) / (2 * L1 * L2);
  if (!(std::abs(c4) <= 1 + Scalar(1e-9))) return;
  const Scalar q4_abs = std::acos(std::clamp(c4, Scalar(-1), Scalar(1)));
  for (Scalar sign : {Scalar(-1), Scalar(1)}) {
    if (sign > 0 && q4_abs == 0) break;
    Scalar q4 = sign * q4_abs;
    if (!pr2_fit_limit(q4, pb.lo[4], pb.hi[4])) continue;
    const Scalar s4 = std::sin(q4), cc4 = std::cos(q4);
    std::array<Scalar, 2> rolls{};
    int roll_count = 0;
    if (std::abs(L2 * s4) < Scalar(1e-12)) {
      rolls[0] = pr2_default_in(pb.lo[3], pb.hi[3]);  // elbow stretched: the roll is free
      roll_count = 1;
    } else {
      const Scalar s3 = r.y() / (L2 * s4);
      if (!(std::abs(s3) <= 1 + Scalar(1e-9))) continue;
      const Scalar base = std::asin(std::clamp(s3, Scalar(-1), Scalar(1)));
      rolls = {base, Scalar(kPi) - base};
      roll_count = std::abs(std::abs(s3) - 1) < Scalar(1e-15) ? 1 : 2;
    }
    for (int k = 0; k < roll_count; ++k) {
      Scalar q3 = rolls[static_cast<std::size_t>(k)];
      if (!pr2_fit_limit(q3, pb.lo[3], pb.hi[3])) continue;
      const Scalar c3 = std::cos(q3), s3 = std::sin(q3);
      const Vec<Scalar, 3> u(L1 + L2 * cc4, L2 * s3 * s4, -L2 * c3 * s4);
      const Scalar x2 = u.x() * r.x() + u.z() * r.z(), y2 = u.z() * r.x() - u.x() * r.z();
      Scalar q2 = fast_atan2(y2, x2);
      if (!pr2_fit_limit(q2, pb.lo[2], pb.hi[2])) continue;
      const Scalar n2 = pr2_norm(x2, y2);
      pr2_solve_wrist(pb, Vec<Scalar, 4>(q1, q2, q3, q4), Vec<Scalar, 4>(c1, x2 / n2, c3, cc4),
                      Vec<Scalar, 4>(s1, y2 / n2, s3, s4), out);
    }
  }
}

/// Validates the request and sets up the problem; false (status InvalidInput) on bad input.
template <class Scalar>
bool pr2_ik_setup(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_BT, Scalar torso, Pr2IkProblem<Scalar>& pb,
                  Pr2IkSolutions<Scalar>& out) noexcept {
  out.clear();
  const bool rigid = X_BT.matrix().allFinite() &&
                     (X_BT.linear().transpose() * X_BT.linear()).isIdentity(Scalar(1e-9)) &&
                     X_BT.linear().determinant() > 0;
  if (!rigid || !std::isfinite(torso) || torso < model.lower()[0] || torso > model.upper()[0]) {
    out.status = Pr2IkStatus::InvalidInput;
    return false;
  }
  pb.model = &model;
  pb.R = X_BT.linear();
  pb.w = X_BT.translation() - Pr2Model<Scalar>::pan_origin(torso) - Pr2Model<Scalar>::kToolOffset * pb.R.col(0);
  pb.torso = torso;
  pb.X_BT = X_BT;
  pb.lo = model.lower();
  pb.hi = model.upper();
  return true;
}

/// The free-joint sweep of pr2_arm_ik on problem `pb` (its visitor, if any, already set).
template <class Scalar>
int pr2_arm_ik_sweep(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_BT, Scalar torso, Scalar free_step,
                     Pr2IkProblem<Scalar>& pb, Pr2IkSolutions<Scalar>& out, Pr2FreeJoint free) noexcept {
  if (!pr2_ik_setup(model, X_BT, torso, pb, out)) return 0;
  if (!(std::isfinite(free_step) && free_step >= Scalar(1e-4))) {
    out.status = Pr2IkStatus::InvalidInput;
    return 0;
  }
  const int joint = free == Pr2FreeJoint::UpperArmRoll ? 3 : 1;
  const Scalar lo = model.lower()[joint], hi = model.upper()[joint];
  const int steps = static_cast<int>(std::floor((hi - lo) / free_step + Scalar(1e-9)));
  for (int k = 0; k <= steps; ++k) {
    const Scalar value = std::min(lo + static_cast<Scalar>(k) * free_step, hi);  // rounding may overshoot hi
    if (free == Pr2FreeJoint::UpperArmRoll) {
      pr2_ik_at_roll(pb, value, out);
    } else {
      pr2_ik_at_pan(pb, value, out);
    }
  }
  return out.count;
}

}  // namespace detail

/// Every solution of the 7 arm joints within the model's limits that puts the tool frame at X_BT
/// (pose in base_footprint, torso height given), with the free joint swept over its whole limit
/// range at `free_step` [rad]: values lower, lower + step, … ≤ upper (the upper-arm roll, as TOORAD's
/// IKFast did, unless `free` says the shoulder pan).
/// @return the number of solutions (= out.size()); out.status says Truncated or InvalidInput (a
///         non-finite or non-rigid pose, torso outside its limits, free_step not finite or < 1e-4).
/// Allocation: none. Complexity: (range / free_step) × (one quadratic + ≤ 8 wrist splits and
/// verifications); ~47 free values for the default 0.1 rad.
template <class Scalar>
int pr2_arm_ik(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_BT, Scalar torso, Scalar free_step,
               Pr2IkSolutions<Scalar>& out, Pr2FreeJoint free = Pr2FreeJoint::UpperArmRoll) noexcept {
  detail::Pr2IkProblem<Scalar> pb;
  return detail::pr2_arm_ik_sweep(model, X_BT, torso, free_step, pb, out, free);
}

/// The same sweep, calling on_solution(i, frames) as solution i is stored, with `frames` the link
/// frames (SerialChainData, base_footprint) of the forward kinematics that verified it: callers
/// that need them (collision tests, Jacobians) need not recompute them. on_solution must not throw.
/// Allocation: none (beyond what on_solution does). Complexity: as pr2_arm_ik.
template <class Scalar, class OnSolution,
          class = std::enable_if_t<std::is_invocable_v<OnSolution&, int, const SerialChainData<Scalar, 8>&>>>
int pr2_arm_ik(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_BT, Scalar torso, Scalar free_step,
               Pr2IkSolutions<Scalar>& out, OnSolution&& on_solution,
               Pr2FreeJoint free = Pr2FreeJoint::UpperArmRoll) noexcept {
  using Fn = std::remove_reference_t<OnSolution>;
  detail::Pr2IkProblem<Scalar> pb;
  pb.visit = [](void* context, int i, const SerialChainData<Scalar, 8>& frames) noexcept {
    (*static_cast<Fn*>(context))(i, frames);
  };
  pb.visit_context = const_cast<void*>(static_cast<const void*>(std::addressof(on_solution)));
  return detail::pr2_arm_ik_sweep(model, X_BT, torso, free_step, pb, out, free);
}

/// Every solution within limits with the free joint held at `free_value` [rad] (it must lie within
/// that joint's limits, else InvalidInput).
/// Allocation: none. Complexity: O(1), at most 8 solutions.
template <class Scalar>
int pr2_arm_ik_at(const Pr2Model<Scalar>& model, const Iso3<Scalar>& X_BT, Scalar torso, Scalar free_value,
                  Pr2IkSolutions<Scalar>& out, Pr2FreeJoint free = Pr2FreeJoint::UpperArmRoll) noexcept {
  detail::Pr2IkProblem<Scalar> pb;
  if (!detail::pr2_ik_setup(model, X_BT, torso, pb, out)) return 0;
  const int joint = free == Pr2FreeJoint::UpperArmRoll ? 3 : 1;
  if (!(free_value >= model.lower()[joint] && free_value <= model.upper()[joint])) {
    out.status = Pr2IkStatus::InvalidInput;
    return 0;
  }
  if (free == Pr2FreeJoint::UpperArmRoll) {
    detail::pr2_ik_at_roll(pb, free_value, out);
  } else {
    detail::pr2_ik_at_pan(pb, free_value, out);
  }
  return out.count;
}

}  // namespace toorad
