#pragma once
/// @file
/// A picture of an executed subtask's sleeve: the cloth as the run left it (each quad of the mesh
/// a patch, coloured by the verdict), the armhole's rim, the tool, over the dressed arm where the
/// cloth last saw it and the person's torso and head, in front and side views.

#include <string>

#include "toorad/body/human_model.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/control/mock_sleeve.hpp"
#include "toorad/core/check.hpp"
#include "toorad/viz/svg.hpp"
#include "toorad/viz/svg_person.hpp"

namespace toorad {

/// The scene of `state` (MockSleeve::state(), from a sleeve built as `sleeve`) for subtask
/// `subtask` of `human` (see the file comment).
/// @throws InvalidArgument if the state's particle count is not the sleeve's or a point is not
///         finite.
/// Allocation: the scene. Complexity: O(particles).
inline SvgScene executed_sleeve_scene(const HumanModel<double>& human, const Subtask& subtask,
                                      const SleeveMesh<double>& sleeve, const MockSleeveState& state) {
  const int n = static_cast<int>(sleeve.armhole.size());
  const auto particles = static_cast<int>(state.positions.cols());
  TOORAD_CHECK(n >= 3 && particles == static_cast<int>(sleeve.mesh.positions.cols()) && particles % n == 0,
               "executed_sleeve_scene: the state has ", particles, " particles, the sleeve ",
               sleeve.mesh.positions.cols());
  const SleeveOutcome outcome = state.verdict.outcome;
  SvgScene scene("sleeve after " + to_string(subtask) + ": " + to_string(outcome));
  const SvgPersonStyle person;
  SvgStyle torso = person.body;
  torso.fill_opacity = 0.3;  // the sleeve on the far arm shows through the body in the side view
  for (BodyPart part : {BodyPart::Chest, BodyPart::Abdomen, BodyPart::Head,
                        subtask.side == Side::Left ? BodyPart::LeftGirdle : BodyPart::RightGirdle})
    scene.add_capsule(human.rest_capsule(part), to_string(part), "", torso);
  const char* limbs[] = {"upper arm", "forearm", "hand"};
  for (std::size_t k = 0; k < 3; ++k)
    scene.add_capsule(state.arm[k], to_string(arm_parts(subtask.side)[k]), limbs[k], person.arm);
  const char* colour = outcome == SleeveOutcome::Success  ? "#2e8b57"
                       : outcome == SleeveOutcome::Caught ? "#e67e22"
                                                          : "#c0392b";
  const SvgStyle patch{colour, colour, 0.4, 0.45};
  const int rings = particles / n;
  for (int k = 0; k + 1 < rings; ++k) {
    for (int j = 0; j < n; ++j) {
      const int a = k * n + j, b = k * n + (j + 1) % n;
      scene.add_polygon(
          {state.positions.col(a), state.positions.col(b), state.positions.col(b + n), state.positions.col(a + n)},
          "sleeve", k == 0 && j == 0 ? "sleeve" : "", patch);
    }
  }
  std::vector<Vec<double, 3>> rim;
  for (int i = 0; i <= n; ++i) rim.push_back(state.positions.col(sleeve.armhole[static_cast<std::size_t>(i % n)]));
  scene.add_polyline(rim, "armhole", "armhole", {"none", "#1f3a5f", 1.6, 1.0});
  scene.add_capsule({state.X_WT.translation(), state.X_WT.translation(), 0.012, 0.012}, "tool", "tool",
                    {"#3d4a5c", "#1b232e", 1.0, 0.9});
  const SleeveVerdict<double>& v = state.verdict;
  scene.add_note("verdict " + std::string(to_string(outcome)) + ": passed the hand " + (v.passed_hand ? "yes" : "no") +
                 ", encircled the arm there " + (v.encircled_at_hand ? "yes" : "no") + ", reached the goal " +
                 (v.reached_goal ? "yes" : "no") + ", stalled " + (v.stalled ? "yes" : "no"));
  std::string forces = "peak cloth force on the tool ";
  detail::svg_number(forces, v.peak_tool_force);
  forces += " N; the armhole ended ";
  detail::svg_number(forces, v.final_rim_progress);
  forces += " m along the arm from the fist's tip";
  scene.add_note(forces);
  return scene;
}

/// The picture of executed_sleeve_scene in front and side views.
/// Allocation: the document. Complexity: O(particles · log particles).
inline std::string executed_sleeve_svg(const HumanModel<double>& human, const Subtask& subtask,
                                       const SleeveMesh<double>& sleeve, const MockSleeveState& state) {
  SvgOptions options;
  options.views = {true, true, false};
  options.floor = false;
  options.pixels_per_meter = 900;
  return render_svg(executed_sleeve_scene(human, subtask, sleeve, state), options);
}

}  // namespace toorad
