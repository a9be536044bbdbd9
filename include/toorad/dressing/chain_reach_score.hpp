#pragma once
/// @file
/// TOORAD's robot score for any robot (ChainRobot): the same questions as robot_reach_score.hpp
/// asks of the PR2 — along the gripper's goal poses, can the arm reach every goal without
/// collision, moving smoothly between goals, and how dexterous is it there — answered with the
/// generic IK (ChainIk) and FCL geometry (RobotCollisionModel).
///
/// Per configuration: the shapes carried by the base (and the lift) are tested against the
/// obstacles once (BaseInCollision). Per goal, in order: X_BG = X_WB⁻¹·X_WG; a goal farther from
/// the first arm joint than the arm's reach bound (ChainRobot::arm_reach) skips IK (OutOfReach);
/// every IK solution within the limits (the lift held at its value); a goal whose gown proxy box hits
/// `gown_obstacles` loses all its solutions; each solution is kept when no shape of the robot
/// touches an obstacle, the robot itself (robot_self_collision) or the gown box (except the shapes
/// carried by the last joint, which holds the gown), and gets the JLWKI of the arm's Jacobian
/// (lift excluded) as value. The graph of the kept solutions (edge iff every non-continuous arm
/// joint moves less than max_joint_step) is built goal by goal as robot_reach_score builds it: a
/// solution no path reaches is not tested, the first goal without nodes ends the evaluation (its
/// outcome says why), and the best path gives R_reach = N_p / N_total, R_manip = Σ JLWKI / N_total.
/// The gown box's x is
/// the horizontal projection of the tool's approach axis (ChainRobot::approach_G; the PR2's x), and
/// it hangs from the tool point T (the sleeve's; for the PR2 4 cm from where its built-in score
/// hangs it, the gripper tool frame: a tool link at the flange, as the Gen3's, would otherwise put
/// the box around the wrist).

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dexterity/isotropy.hpp"
#include "toorad/dressing/robot_goal.hpp"
#include "toorad/dressing/robot_reach_score.hpp"
#include "toorad/geometry/collision_world.hpp"
#include "toorad/ik_graph/layered_graph.hpp"
#include "toorad/robot/chain_ik.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"

namespace toorad {

/// Obstacles of a generic robot score, as FCL objects (geometry/fcl_shapes.hpp makes them from a
/// CollisionWorld); either may be null.
struct ChainRobotEnvironment {
  const std::vector<fcl::CollisionObjectd>* obstacles = nullptr;  ///< every robot shape
  const CollisionWorld<double>* gown_obstacles = nullptr;         ///< tested against the gown proxy box
};

/// Buffers of chain_reach_score for up to `max_goals` goals (the IK's solutions per goal, their
/// collision verdicts and values, the graph), allocated once.
class ChainReachWorkspace {
 public:
  ChainReachWorkspace(const ChainRobot& robot, int max_goals = 20)
      : max_goals_(max_goals > 0 ? max_goals : 1),
        capacity_(robot.ik().options().capacity),
        frames_(robot.chain()),
        posed_(robot.collision()) {
    const auto n = static_cast<std::size_t>(max_goals_);
    ik_.reserve(n);
    for (std::size_t g = 0; g < n; ++g) ik_.push_back(std::make_unique<ChainIkData>(robot.ik()));
    value_.resize(n * static_cast<std::size_t>(capacity_));
    valid_count_.resize(n);
    outcome_.resize(n);
    graph_.reserve(n, n * static_cast<std::size_t>(capacity_));
  }
  int max_goals() const noexcept { return max_goals_; }
  GoalOutcome outcome(int g) const noexcept { return outcome_[static_cast<std::size_t>(g)]; }
  /// IK solutions of goal g (before collision filtering).
  const ChainIkData& ik_solutions(int g) const noexcept { return *ik_[static_cast<std::size_t>(g)]; }
  /// Collision-free solutions of goal g that a path from goal 0 reaches (see robot_reach_score).
  int valid_solutions(int g) const noexcept { return valid_count_[static_cast<std::size_t>(g)]; }
  /// Configuration (all n joints) of the path at goal g < depth.
  const ChainConfig<double>& path_config(int g) const noexcept {
    return (*ik_[static_cast<std::size_t>(g)])[graph_.path()[static_cast<std::size_t>(g)]];
  }
  double path_value(int g) const noexcept {
    return value_[slot(g) + static_cast<std::size_t>(graph_.path()[static_cast<std::size_t>(g)])];
  }

 private:
  friend RobotReachScore<double> chain_reach_score(const ChainRobot&, const std::vector<RobotGoal<double>>&,
                                                   const Iso3<double>&, double, const ChainRobotEnvironment&,
                                                   ChainReachWorkspace&, const RobotReachOptions<double>&);
  std::size_t slot(int g) const noexcept { return static_cast<std::size_t>(g) * static_cast<std::size_t>(capacity_); }

  int max_goals_;
  int capacity_;
  std::vector<std::unique_ptr<ChainIkData>> ik_;
  std::vector<double> value_;  // per goal and IK solution, the JLWKI of the graph's nodes
  std::vector<int> valid_count_;
  std::vector<GoalOutcome> outcome_;
  RobotChainData<double> frames_;
  RobotCollisionData posed_;
  LayeredGraphWorkspace<double> graph_;
};

namespace detail {
/// JLWKI of the arm columns of J at q, for an arm of N joints starting at `first`.
template <int N>
double chain_arm_jlwki(const ChainRobot& robot, const ChainJacobian<double>& J, const ChainConfig<double>& q,
                       double log_phi, double lambda) noexcept {
  const int first = robot.first_arm_joint();
  const Mat<double, 6, N> J_arm = J.middleCols<N>(first);
  Vec<double, N> q_arm, lower, upper;
  std::array<bool, static_cast<std::size_t>(N)> continuous{};
  for (int i = 0; i < N; ++i) {
    q_arm[i] = q[first + i];
    lower[i] = robot.limits().lower[first + i];
    upper[i] = robot.limits().upper[first + i];
    continuous[static_cast<std::size_t>(i)] = robot.chain().description(first + i).continuous;
  }
  return jlwki_validated(J_arm, q_arm, lower, upper, continuous, log_phi, lambda);
}
}  // namespace detail

/// Scores the robot with its base link at X_WB and its lift (if any) at `lift` [m] for `goals`
/// (X_WG: the pose of the robot's tool link in W), see the file comment.
/// @param ws made for this robot, sized for at least goals.size() goals (else InvalidInput, as for
///        a non-finite pose or a lift outside its limits).
/// Allocation: the gown box's FCL object once per call, and FCL's queries. Complexity: per goal up
/// to the first without nodes, one ChainIk sweep; per solution edge tests against the previous
/// goal's nodes until one links, then a forward kinematics, the posing of every shape and FCL
/// tests pruned by bounding boxes, one JLWKI.
inline RobotReachScore<double> chain_reach_score(const ChainRobot& robot, const std::vector<RobotGoal<double>>& goals,
                                                 const Iso3<double>& X_WB, double lift,
                                                 const ChainRobotEnvironment& env, ChainReachWorkspace& ws,
                                                 const RobotReachOptions<double>& options = {}) {
  RobotReachScore<double> score;
  const int n = static_cast<int>(goals.size());
  const RobotChain<double>& chain = robot.chain();
  const int lift_joint = robot.lift_joint();
  const bool lift_ok =
      lift_joint < 0 || (lift >= robot.limits().lower[lift_joint] && lift <= robot.limits().upper[lift_joint]);
  if (n > ws.max_goals_ || !X_WB.matrix().allFinite() || !std::isfinite(lift) || !lift_ok ||
      !(options.phi > 0 && options.phi < 1) || !(options.lambda > 0)) {
    score.status = RobotReachStatus::InvalidInput;
    return score;
  }
  if (n == 0) return score;
  const Iso3<double> X_BW = X_WB.inverse();
  const RobotCollisionModel& collision = robot.collision();
  const int last_frame = chain.size() - 1;

  // The base's (and the lift's) shapes: once per configuration.
  const ChainConfig<double> q_ref = robot.reference_config(lift);
  forward_kinematics(chain, ws.frames_, q_ref);
  pose_robot_collision(collision, ws.posed_, ws.frames_, X_WB);
  const int body_frame = lift_joint >= 0 ? lift_joint : -1;
  auto touches_obstacle = [&](int k) {
    if (!env.obstacles) return -1;
    const fcl::CollisionObjectd& object = ws.posed_.objects[static_cast<std::size_t>(k)];
    for (std::size_t o = 0; o < env.obstacles->size(); ++o)
      if (detail::objects_collide(object, (*env.obstacles)[o])) return static_cast<int>(o);
    return -1;
  };
  for (int k = 0; k < collision.size(); ++k) {
    if (collision.frame(k) > body_frame) continue;
    const int hit = touches_obstacle(k);
    if (hit >= 0) {
      score.status = RobotReachStatus::BaseInCollision;
      score.base_obstacle = hit;
      return score;
    }
  }

  const int arm = chain.size() - robot.first_arm_joint();
  std::array<bool, 7> continuous{};
  for (int i = 0; i < arm; ++i)
    continuous[static_cast<std::size_t>(i)] = chain.description(robot.first_arm_joint() + i).continuous;
  const double log_phi = std::log(options.phi);
  const Vec<double, 3> approach_G = robot.approach_G();
  const Vec<double, 3> p_GT = robot.X_GT_right().translation();  // the same for either arm
  const Vec<double, 3> p_BA = robot.arm_origin_B(q_ref);
  ChainJacobian<double> J;
  fcl::CollisionObjectd gown(
      std::make_shared<fcl::Boxd>(options.gown_box_size.x(), options.gown_box_size.y(), options.gown_box_size.z()));
  const int first = robot.first_arm_joint();
  ws.graph_.start();
  for (int g = 0; g < n; ++g) {
    const auto gi = static_cast<std::size_t>(g);
    GoalOutcome& outcome = ws.outcome_[gi];
    int& kept = ws.valid_count_[gi];
    kept = 0;
    const RobotGoal<double>& goal = goals[gi];
    ChainIkData& ik = *ws.ik_[gi];
    const Iso3<double> X_BG = X_BW * goal.X_WG;
    if ((X_BG.translation() - p_BA).norm() > robot.arm_reach() + 1e-9) {
      outcome = GoalOutcome::OutOfReach;
      break;
    }
    if (solve_chain_ik(robot.ik(), ik, X_BG, q_ref) == 0) {
      outcome = GoalOutcome::NoIkSolution;
      break;
    }
    bool gown_box = false, gown_blocked = false;
    if (goal.check_gown_box) {
      // The gown box hangs from the sleeve's tool point and takes its x from the approach axis (the
      // PR2's hangs from its gripper tool frame, 4 cm from the tool point, with the gripper's x).
      Iso3<double> X_WA = goal.X_WG;  // gown_proxy_box reads the translation and the x column only
      X_WA.translation() = goal.X_WG * p_GT;
      X_WA.linear().col(0) = goal.X_WG.linear() * approach_G;
      const OrientedBox<double> box = detail::gown_proxy_box(X_WA, options);
      gown_box = true;
      gown_blocked = env.gown_obstacles &&
                     first_collision(*env.gown_obstacles, CollisionShape<double>::of(box), options.margin) >= 0;
      gown.setTransform(box.X_WB);
      gown.computeAABB();
    }
    // A solution no path reaches is skipped before any test (`linked`: false only to tell NoEdge
    // from InCollision once the goal has ended the path; then the first free solution settles it).
    auto collides = [&](int s) {
      forward_kinematics(chain, ws.frames_, ik[s]);
      pose_robot_collision(collision, ws.posed_, ws.frames_, X_WB);
      bool hit = robot_self_collision(collision, ws.posed_).first >= 0;
      for (int k = 0; k < collision.size() && !hit; ++k) {
        if (collision.frame(k) <= body_frame) continue;  // tested with the configuration
        hit = touches_obstacle(k) >= 0;
        if (!hit && gown_box && collision.frame(k) != last_frame)
          hit = detail::objects_collide(ws.posed_.objects[static_cast<std::size_t>(k)], gown);
      }
      return hit;
    };
    const ChainIkData* previous = g > 0 ? ws.ik_[gi - 1].get() : nullptr;
    auto linked = [&](int s) {
      return !previous || ws.graph_.find_parent([&](int i) {
        return joint_step_within((*previous)[i].segment(first, arm), ik[s].segment(first, arm), continuous,
                                 options.max_joint_step);
      });
    };
    ws.graph_.open_layer();
    bool unlinked = false;
    for (int s = 0; s < ik.size() && !gown_blocked; ++s) {
      if (!linked(s)) {
        unlinked = true;
        continue;
      }
      if (collides(s)) continue;
      geometric_jacobian(chain, ws.frames_, J);
      const double value = arm == 7 ? detail::chain_arm_jlwki<7>(robot, J, ik[s], log_phi, options.lambda)
                                    : detail::chain_arm_jlwki<6>(robot, J, ik[s], log_phi, options.lambda);
      ws.value_[ws.slot(g) + static_cast<std::size_t>(s)] = value;
      kept += ws.graph_.add_node(value, s);
    }
    if (kept == 0) {
      bool unlinked_free = false;
      for (int s = 0; unlinked && s < ik.size() && !gown_blocked && !unlinked_free; ++s)
        unlinked_free = !linked(s) && !collides(s);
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
