#pragma once
/// @file
/// The planner's problem for a profile: its body model, both arms' range of motion, the
/// wheelchair, the arms to dress and the candidate sequences (no sleeve maps: the caller adds
/// those it loaded).

#include "toorad/body/human_model.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/dressing/planner.hpp"

namespace toorad {

/// The PlannerProblem of a (validated) profile, with the default robot, checks and weights.
/// @throws InvalidArgument if the profile's measurements are invalid (HumanModel's checks).
inline PlannerProblem planner_problem(const Profile& profile) {
  PlannerProblem p;
  p.human = HumanModel<double>(profile.body);
  p.left_rom = profile.left_rom;
  p.right_rom = profile.right_rom;
  if (profile.wheelchair) p.wheelchair.emplace(*profile.wheelchair);
  p.dress = profile.dress;
  p.sequences = profile.subtask_sequences;
  return p;
}

}  // namespace toorad
