#pragma once
/// @file
/// The planner's problem: the person (body model, both arms' range of motion, the wheelchair), the
/// arms to dress, the candidate sequences, the sleeve maps and the robot; and the problem of a
/// profile (no sleeve maps: the caller adds those it loaded).

#include <memory>
#include <optional>
#include <vector>

#include "toorad/body/human_model.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/sleeve_maps.hpp"
#include "toorad/dressing/subtask_evaluation.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_model.hpp"

namespace toorad {

/// The person and the world the planner plans for.
struct PlannerProblem {
  HumanModel<double> human;
  RangeOfMotion<double> left_rom, right_rom;
  std::optional<Wheelchair<double>> wheelchair;
  std::vector<Side> dress = {Side::Left, Side::Right};  ///< arms the robot dresses
  std::vector<std::vector<Subtask>> sequences;          ///< candidate sequences
  SleeveMaps sleeve_maps;  ///< per subtask kind (and the held forearm's); none: the map check is skipped
  Pr2Model<double> robot;  ///< the built-in PR2, unless chain_robot is set
  /// Any other robot (a robot file's, urdf/robot_file.hpp): the robot level then searches what
  /// its mount leaves free with the generic score (chain_robot_search.hpp).
  std::shared_ptr<const ChainRobot> chain_robot;
  ArmFeasibilityOptions<double> checks;
  ObjectiveWeights<double> weights;
  double psi = 0.1;  ///< per-subtask cost of a sequence

  const RangeOfMotion<double>& rom(Side side) const noexcept { return side == Side::Left ? left_rom : right_rom; }
};

/// The PlannerProblem of a (validated) profile, with the default robot, checks and weights; its
/// sequences are the profile's for its assistance (assisted_sequences).
/// @throws InvalidArgument if the profile's measurements are invalid (HumanModel's checks).
inline PlannerProblem planner_problem(const Profile& profile) {
  PlannerProblem p;
  p.human = HumanModel<double>(profile.body);
  p.left_rom = profile.left_rom;
  p.right_rom = profile.right_rom;
  if (profile.wheelchair) p.wheelchair.emplace(*profile.wheelchair);
  p.dress = profile.dress;
  p.sequences = assisted_sequences(profile.subtask_sequences, profile.assistance);
  return p;
}

}  // namespace toorad
