#pragma once
/// @file
/// TOORAD's robot score for one robot configuration c_r = (x, y, θ, z): along the gripper's goal
/// poses, can the PR2's right arm reach every goal without collision, moving smoothly between
/// goals, and how dexterous is it there?
///
/// Per goal (in order): the goal is brought into base_footprint; a goal beyond the arm's reach
/// sphere around the shoulder-pan joint (a + L1 + L2 + d = 1.001 m) skips IK; the IK sweep gives
/// every solution within limits; a goal whose gown proxy box (hanging from the tool, see
/// RobotReachOptions) hits `gown_obstacles` loses all its solutions; each remaining solution is
/// kept when none of the arm's primitives comes within `margin` of an obstacle, of the gown box
/// (except the gripper, which holds the gown) or of the robot's own base and torso, and gets its
/// JLWKI as value. The kept solutions are the nodes of a layered graph (edge iff every
/// non-continuous joint moves less than max_joint_step) whose best path gives R_reach = N_p /
/// N_total and R_manip = Σ JLWKI / N_total. Before all that, the base and torso are tested against
/// the obstacles once.
///
/// The graph is built goal by goal (LayeredGraphWorkspace's incremental form), so that no work is
/// spent where no path can go: a solution without an edge from the previous goal's nodes is neither
/// collision-tested nor valued, and the first goal left without nodes ends the evaluation — its
/// outcome says why (NoIkSolution, InCollision, or NoEdge when some of its solutions are free but
/// none links to the path so far); the goals after it are NotEvaluated. The best path, and so the
/// score, is the one the whole graph of every collision-free solution has, bit for bit.
///
/// Two shortcuts keep this exact and cheap: the parts rigid with the tool (gripper, wrist; see
/// Pr2CollisionPrimitive::tool_rigid) are the same for every solution of a goal and are tested
/// once per goal; the pan and lift links' parts are tested only against the obstacles whose
/// bounding spheres meet the sphere around the pan joint that holds them
/// (Pr2Model::shoulder_bound_radius), and the others only against those that meet the goal's
/// sphere around the lift → elbow → wrist chain (chain_bound_radius); a part with nothing near is
/// not even posed.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dexterity/isotropy.hpp"
#include "toorad/dressing/robot_goal.hpp"
#include "toorad/geometry/collision_world.hpp"
#include "toorad/geometry/shape_set.hpp"
#include "toorad/ik_graph/layered_graph.hpp"
#include "toorad/robot/pr2_collision.hpp"
#include "toorad/robot/pr2_ik.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// What became of a goal in a robot score.
enum class GoalOutcome : std::uint8_t {
  OnPath,        ///< a node of the best path
  OutOfReach,    ///< beyond the arm's reach sphere: IK skipped
  NoIkSolution,  ///< IK found no solution within the joint limits
  InCollision,   ///< every IK solution (or the gown box) collides
  NoEdge,        ///< collision-free solutions exist, but none is one joint step from the path so far
  NotEvaluated,  ///< after the goal that ended the path: skipped
};

/// Snake-case name of a goal outcome.
constexpr const char* to_string(GoalOutcome o) noexcept {
  constexpr const char* kNames[] = {"on_path",      "out_of_reach", "no_ik_solution",
                                    "in_collision", "no_edge",      "not_evaluated"};
  const int i = static_cast<int>(o);
  return i >= 0 && i < 6 ? kNames[i] : "unknown";
}

/// Settings of the robot score (defaults: TOORAD's).
template <class Scalar>
struct RobotReachOptions {
  Scalar free_step = Scalar(0.1);                    ///< IK upper-arm-roll step [rad]
  Scalar max_joint_step = Scalar(40.0 * kPi / 180);  ///< edge threshold [rad]
  Scalar margin = 0;                                 ///< collision margin [m]
  Vec<Scalar, 3> gown_box_size = Vec<Scalar, 3>(Scalar(0.08), Scalar(0.12), Scalar(0.30));  ///< full size [m]
  Scalar gown_box_drop = Scalar(0.15);  ///< its centre below the tool point [m]; z up, x = horizontal tool x
  Scalar phi = Scalar(0.5);             ///< JLWKI φ
  Scalar lambda = Scalar(0.05);         ///< JLWKI λ
};

/// Obstacles the robot is tested against (any may be null = none).
template <class Scalar>
struct RobotEnvironment {
  const CollisionWorld<Scalar>* obstacles = nullptr;       ///< person, wheelchair, …: every robot part
  const CollisionWorld<Scalar>* gown_obstacles = nullptr;  ///< tested against the gown proxy box
};

/// Outcome of a robot score.
enum class RobotReachStatus : std::uint8_t {
  Ok,
  BaseInCollision,  ///< the base or torso hits an obstacle: no goal evaluated, score 0
  InvalidInput,     ///< non-finite configuration, spine outside the torso limits, too many goals or bad options
};

/// The score and what decided it.
template <class Scalar>
struct RobotReachScore {
  RobotReachStatus status = RobotReachStatus::Ok;
  Scalar reach = 0;           ///< R_reach ∈ [0, 1]
  Scalar manipulability = 0;  ///< R_manip ∈ [0, 1]
  bool complete = false;      ///< the path visits every goal
  int depth = 0;              ///< goals on the path (a prefix of the goals)
  int base_obstacle = -1;     ///< for BaseInCollision: index of the obstacle hit
};

/// Buffers of robot_reach_score for up to `max_goals` goals, allocated once (≈ 60 KB per goal; plus
/// one index per obstacle, on the first call with a world that large); holds the per-goal
/// outcomes, solution sets and the best path of the last call.
template <class Scalar>
class RobotReachWorkspace {
 public:
  using ArmJoints = Vec<Scalar, 7>;
  explicit RobotReachWorkspace(int max_goals = 20) : max_goals_(max_goals > 0 ? max_goals : 1) {
    const auto n = static_cast<std::size_t>(max_goals_);
    ik_.resize(n);
    value_.resize(n * Pr2IkSolutions<Scalar>::kCapacity);
    valid_count_.resize(n);
    outcome_.resize(n);
    graph_.reserve(n, n * Pr2IkSolutions<Scalar>::kCapacity);
  }
  int max_goals() const noexcept { return max_goals_; }
  /// Outcome of goal g of the last call.
  GoalOutcome outcome(int g) const noexcept { return outcome_[static_cast<std::size_t>(g)]; }
  /// IK solutions of goal g (before collision filtering).
  const Pr2IkSolutions<Scalar>& ik_solutions(int g) const noexcept { return ik_[static_cast<std::size_t>(g)]; }
  /// Collision-free solutions of goal g that a path from goal 0 reaches (the nodes of its layer of
  /// the graph). A solution with no edge from the previous goal's nodes is not tested at all.
  int valid_solutions(int g) const noexcept { return valid_count_[static_cast<std::size_t>(g)]; }
  /// Arm configuration (7 joints) of the path at goal g < depth.
  const ArmJoints& path_config(int g) const noexcept {
    return ik_[static_cast<std::size_t>(g)][graph_.path()[static_cast<std::size_t>(g)]];
  }
  /// JLWKI of the path node at goal g < depth.
  Scalar path_value(int g) const noexcept {
    return value_[slot(g) + static_cast<std::size_t>(graph_.path()[static_cast<std::size_t>(g)])];
  }

 private:
  template <class S>
  friend RobotReachScore<S> robot_reach_score(const Pr2Model<S>&, const std::vector<RobotGoal<S>>&,
                                              const RobotBasePose<S>&, const RobotEnvironment<S>&,
                                              RobotReachWorkspace<S>&, const RobotReachOptions<S>&);
  std::size_t slot(int g) const noexcept { return static_cast<std::size_t>(g) * Pr2IkSolutions<Scalar>::kCapacity; }

  int max_goals_;
  std::vector<Pr2IkSolutions<Scalar>> ik_;
  std::vector<Scalar> value_;  ///< per goal and IK solution, the JLWKI of the graph's nodes
  std::vector<int> valid_count_;
  std::vector<GoalOutcome> outcome_;
  Pr2Shapes<Scalar> posed_;           ///< the robot's primitives in W (base and torso: this configuration's)
  ShapeSet<Scalar> near_shoulder_;    ///< obstacles near the pan and lift links (this configuration's)
  ShapeSet<Scalar> near_chain_;       ///< obstacles near the lift → elbow → wrist chain (this goal's)
  ShapeSet<Scalar> near_chain_body_;  ///< the same plus the base and torso (for links that can reach them)
  LayeredGraphWorkspace<Scalar> graph_;
};

namespace detail {
/// The gown proxy box for a tool pose: centre `drop` below the tool point, z up, x along the
/// horizontal projection of the tool x axis (W's x when the tool points straight up or down).
template <class Scalar>
OrientedBox<Scalar> gown_proxy_box(const Iso3<Scalar>& X_WG, const RobotReachOptions<Scalar>& o) noexcept {
  Vec<Scalar, 3> x = X_WG.linear().col(0);
  x.z() = 0;
  x = x.norm() > Scalar(1e-9) ? Vec<Scalar, 3>(x.normalized()) : Vec<Scalar, 3>::UnitX();
  OrientedBox<Scalar> box;
  box.X_WB.linear().col(0) = x;
  box.X_WB.linear().col(1) = Vec<Scalar, 3>::UnitZ().cross(x);
  box.X_WB.linear().col(2) = Vec<Scalar, 3>::UnitZ();
  box.X_WB.translation() = X_WG.translation() - o.gown_box_drop * Vec<Scalar, 3>::UnitZ();
  box.half_size = o.gown_box_size / 2;
  return box;
}
/// The score from the best path over `goals` goals: R_reach and R_manip per goal.
template <class Scalar>
void summarize_reach_path(const LayeredPathSummary& path, int goals, RobotReachScore<Scalar>& score) noexcept {
  score.depth = path.depth;
  score.complete = path.depth == goals;
  score.reach = static_cast<Scalar>(path.depth) / static_cast<Scalar>(goals);
  score.manipulability = static_cast<Scalar>(path.total) / static_cast<Scalar>(goals);
}
}  // namespace detail

/// Scores robot configuration `c` for `goals` (see the file comment).
/// @param ws sized for at least goals.size() goals (else status InvalidInput). IK solutions beyond
///        Pr2IkSolutions::kCapacity (only with a very fine free_step) are ignored; the goal's
///        ws.ik_solutions(g).status then says Truncated.
/// Allocation: none once ws has seen an obstacle world of this size.
/// Complexity: per goal up to the first without nodes, one IK sweep (~47 closed-form solves) and
/// one test of the tool-rigid parts against every obstacle; per IK solution, edge tests against the
/// previous goal's nodes until one links (all of them when none does), then (on the link frames
/// the IK verified it with) ~6 × |obstacles near the arm| bounding-sphere tests, one Jacobian and
/// one JLWKI; at the goal that ends the path, when its solutions are free but unlinked, one more
/// sweep.
template <class Scalar>
RobotReachScore<Scalar> robot_reach_score(const Pr2Model<Scalar>& model, const std::vector<RobotGoal<Scalar>>& goals,
                                          const RobotBasePose<Scalar>& c, const RobotEnvironment<Scalar>& env,
                                          RobotReachWorkspace<Scalar>& ws,
                                          const RobotReachOptions<Scalar>& options = RobotReachOptions<Scalar>{}) {
  using Model = Pr2Model<Scalar>;
  RobotReachScore<Scalar> score;
  const int n = static_cast<int>(goals.size());
  ws.graph_.start();
  for (int g = 0; g < std::min(n, ws.max_goals_); ++g) {
    ws.outcome_[static_cast<std::size_t>(g)] = GoalOutcome::NotEvaluated;
    ws.valid_count_[static_cast<std::size_t>(g)] = 0;
    ws.ik_[static_cast<std::size_t>(g)].clear();
  }
  const Scalar z = c[3];
  const RobotReachOptions<Scalar>& o = options;
  const bool options_ok = std::isfinite(o.free_step) && o.free_step >= Scalar(1e-4) && o.max_joint_step > 0 &&
                          std::isfinite(o.margin) && o.margin >= 0 && o.gown_box_size.allFinite() &&
                          (o.gown_box_size.array() >= 0).all() && std::isfinite(o.gown_box_drop) && o.phi > 0 &&
                          o.phi < 1 && std::isfinite(o.lambda) && o.lambda > 0;
  if (!options_ok || n > ws.max_goals_ || !c.allFinite() || z < model.lower()[0] || z > model.upper()[0]) {
    score.status = RobotReachStatus::InvalidInput;
    return score;
  }
  if (n == 0) return score;
  const auto world_size = static_cast<std::size_t>(env.obstacles ? env.obstacles->size() : 0);
  if (ws.near_chain_.capacity() < world_size) {  // only when the world grew
    ws.near_shoulder_.reserve(world_size);
    ws.near_chain_.reserve(world_size);
    ws.near_chain_body_.reserve(world_size + Model::kPrimitives);
  }
  const Iso3<Scalar> X_WB = base_footprint_pose(c);
  const Iso3<Scalar> X_BW = X_WB.inverse();

  // Base and torso: once per configuration.
  Pr2Shapes<Scalar>& posed = ws.posed_;
  SerialChainData<Scalar, 8> data;
  Vec<Scalar, 8> q = Vec<Scalar, 8>::Zero();
  q[0] = z;
  pr2_forward_kinematics(model, data, q);
  int first_arm = 0;
  while (first_arm < Model::kPrimitives && model.primitives()[static_cast<std::size_t>(first_arm)].link <= 0)
    ++first_arm;
  pose_pr2_primitives(model, X_WB, data, posed, 0, first_arm);
  if (env.obstacles) {
    for (int i = 0; i < first_arm; ++i) {
      const int hit = first_collision(*env.obstacles, posed.shapes[static_cast<std::size_t>(i)], options.margin);
      if (hit >= 0) {
        score.status = RobotReachStatus::BaseInCollision;
        score.base_obstacle = hit;
        return score;
      }
    }
  }

  // Obstacles that the pan and lift links can reach: near the pan joint, for every goal.
  const Vec<Scalar, 3> pan = Model::pan_origin(z);
  const Vec<Scalar, 3> pan_W = X_WB * pan;
  ws.near_shoulder_.clear();
  if (env.obstacles) {
    const BoundingSphere<Scalar> shoulder{pan_W, model.shoulder_bound_radius()};
    ws.near_shoulder_.add_near(*env.obstacles, shoulder, options.margin);
  }
  const Vec<Scalar, 7> lower = model.lower().template tail<7>(), upper = model.upper().template tail<7>();
  std::array<bool, 7> continuous{};
  for (int i = 0; i < 7; ++i)
    continuous[static_cast<std::size_t>(i)] = model.continuous()[static_cast<std::size_t>(i) + 1];
  const Scalar log_phi = std::log(options.phi);  // options and the model's limits are validated
  for (int g = 0; g < n; ++g) {
    const auto gi = static_cast<std::size_t>(g);
    GoalOutcome& outcome = ws.outcome_[gi];
    const RobotGoal<Scalar>& goal = goals[gi];
    const Iso3<Scalar> X_BG = X_BW * goal.X_WG;
    if ((X_BG.translation() - pan).norm() > Model::kArmReach + Scalar(1e-9)) {
      outcome = GoalOutcome::OutOfReach;
      break;
    }
    bool gown_box = false;
    bool gown_blocked = false;  // the gown box itself hits an obstacle: every solution fails
    CollisionShape<Scalar> gown;
    if (goal.check_gown_box) {
      gown = CollisionShape<Scalar>::of(detail::gown_proxy_box(goal.X_WG, options));
      gown_box = true;
      gown_blocked = env.gown_obstacles && first_collision(*env.gown_obstacles, gown, options.margin) >= 0;
    }
    // Obstacles (and base and torso parts) that the lift → elbow → wrist chain can reach for this
    // goal: its points x satisfy |x − pan| + |x − wrist| ≤ a + L1 + L2, so lie in the sphere of
    // that half-length around the midpoint.
    ws.near_chain_.clear();
    ws.near_chain_body_.clear();
    if (!gown_blocked) {
      const Vec<Scalar, 3> wrist_W =
          X_WB * Vec<Scalar, 3>(X_BG.translation() - Model::kToolOffset * X_BG.linear().col(0));
      const BoundingSphere<Scalar> chain{(pan_W + wrist_W) / 2,
                                         (Model::kArmReach - Model::kToolOffset) / 2 + model.chain_bound_radius()};
      if (env.obstacles) ws.near_chain_.add_near(*env.obstacles, chain, options.margin);
      ws.near_chain_body_ = ws.near_chain_;           // within its reserved capacity: no allocation
      for (int j = 0; j < Model::kPrimitives; ++j) {  // ids after the world's
        const CollisionShape<Scalar>& body = posed.shapes[static_cast<std::size_t>(j)];
        if (pr2_primitive_is_body(model, j) && !spheres_apart(body.bound, chain, options.margin))
          ws.near_chain_body_.add(body, static_cast<int>(world_size) + j);
      }
    }
    // What a non-rigid arm primitive can hit: the pan and lift links' near the shoulder, the
    // others' near the chain (plus the base and torso for the links that can reach them).
    auto near_set = [&](int i) -> const ShapeSet<Scalar>& {
      if (model.primitives()[static_cast<std::size_t>(i)].link <= Model::kLastShoulderLink) return ws.near_shoulder_;
      return pr2_primitive_reaches_body(model, i) ? ws.near_chain_body_ : ws.near_chain_;
    };
    // One arm primitive against everything it must clear: obstacles (all of them for the parts
    // rigid with the tool, tested once; the near ones for the others), the robot's own base and
    // torso, and the gown box (not the gripper, which holds the gown).
    auto tests_gown = [&](int i) { return model.primitives()[static_cast<std::size_t>(i)].link < Model::kJoints - 1; };
    auto primitive_collides = [&](int i) {
      const CollisionShape<Scalar>& part = posed.shapes[static_cast<std::size_t>(i)];
      const Pr2CollisionPrimitive<Scalar>& primitive = model.primitives()[static_cast<std::size_t>(i)];
      if (primitive.tool_rigid) {
        if (env.obstacles && first_collision(*env.obstacles, part, options.margin) >= 0) return true;
        if (pr2_primitive_hits_body(model, posed, i, options.margin)) return true;
      } else if (near_set(i).first_within(part, options.margin) >= 0) {
        return true;
      }
      return gown_box && tests_gown(i) && shapes_within(part, gown, options.margin);
    };
    // Each IK solution is tested as the IK stores it, on the link frames that verified it. Parts
    // rigid with the tool (gripper, wrist) are the same for every solution: tested on the first.
    // A solution no path reaches is skipped before any test (`linked`: false only to tell NoEdge
    // from InCollision once the goal has ended the path; then the first free solution settles it).
    Pr2IkSolutions<Scalar>& ik = ws.ik_[gi];
    int& kept = ws.valid_count_[gi];
    bool rigid_parts_clear = true;
    bool linked = true;
    int unlinked = 0;
    bool unlinked_free = false;
    const Pr2IkSolutions<Scalar>* previous = g > 0 ? &ws.ik_[gi - 1] : nullptr;
    auto test_solution = [&](int k, const SerialChainData<Scalar, 8>& frames) noexcept {
      if (gown_blocked || unlinked_free) return;
      if (k == 0) {
        pose_pr2_primitives(model, X_WB, frames, posed, first_arm, Model::kPrimitives);
        for (int i = first_arm; rigid_parts_clear && i < Model::kPrimitives; ++i)
          if (model.primitives()[static_cast<std::size_t>(i)].tool_rigid && primitive_collides(i))
            rigid_parts_clear = false;
      }
      if (!rigid_parts_clear) return;
      if (linked && previous && !ws.graph_.find_parent([&](int i) {
            return joint_step_within((*previous)[i], ik[k], continuous, static_cast<double>(options.max_joint_step));
          })) {
        ++unlinked;
        return;
      }
      for (int i = first_arm; i < Model::kPrimitives; ++i) {
        if (model.primitives()[static_cast<std::size_t>(i)].tool_rigid) continue;
        if (near_set(i).size() == 0 && !(gown_box && tests_gown(i))) continue;  // nothing it could hit
        pose_pr2_primitive(model, i, X_WB, frames, posed.shapes[static_cast<std::size_t>(i)]);
        if (primitive_collides(i)) return;
      }
      if (!linked) {
        unlinked_free = true;
        return;
      }
      Mat<Scalar, 6, 8> J;
      geometric_jacobian(model.chain(), frames, J);
      const Mat<Scalar, 6, 7> J_arm = J.template rightCols<7>();
      const Scalar value =
          detail::jlwki_validated(J_arm, Vec<Scalar, 7>(ik[k]), lower, upper, continuous, log_phi, options.lambda);
      ws.value_[ws.slot(g) + static_cast<std::size_t>(k)] = value;
      kept += ws.graph_.add_node(value, k);
    };
    ws.graph_.open_layer();
    if (pr2_arm_ik(model, X_BG, z, options.free_step, ik, test_solution) == 0) {
      outcome = GoalOutcome::NoIkSolution;
      break;
    }
    if (kept == 0) {
      if (unlinked > 0) {  // the same sweep again, testing the solutions no path reaches
        linked = false;
        rigid_parts_clear = true;
        pr2_arm_ik(model, X_BG, z, options.free_step, ik, test_solution);
      }
      outcome = unlinked_free ? GoalOutcome::NoEdge : GoalOutcome::InCollision;
      break;
    }
    outcome = GoalOutcome::OnPath;  // every goal with nodes is on the best path (it passes them all)
  }

  const LayeredPathSummary path = ws.graph_.finish();
  detail::summarize_reach_path(path, n, score);
  return score;
}

}  // namespace toorad
