#pragma once
/// @file
/// plan.json: the planner's answer for one person, as the executor and people read it. Format 1
/// (JSON Schema: examples/data/schema/plan.schema.json):
/// ```
/// { "toorad_plan": 1, "toorad_version": "0.1.0", "profile": "50th-percentile", "profile_hash": "…",
///   "budget": "fast", "seed": 1234, "dress": ["left", "right"],
///   "robot": {"name": "pr2", "file_hash": null | "…", "mount": {"type", "height_m" | "pose"},
///             "joints": ["r_shoulder_pan_joint", …]},
///   "garment": {"name": "hospital-gown", "file_hash": null | "…"},
///   "feasible": true, "reason": "",
///   "sequence": ["left_all", "right_all"], "objective": 9.73,
///   "candidates": [{"sequence": [...], "feasible": true, "score": 9.73, "reason": ""}, ...],
///   "assistance": {"profile": "either", "chosen": "hold_out", "best_pull": 9.6, "best_hold_out": 9.7},
///   "subtasks": [{ "name": "left_all", "arm": "left", "subtask": "all",
///                  "arm_angles_deg": [4], "arm_angles_rad": [4],
///                  "robot": {"x_m", "y_m", "theta_rad", "spine_m"}, "base_W": {"p_m", "q_wxyz"},
///                  "goals": [{"tool_W": {"p_m": [3], "q_wxyz": [4]}, "gripper_W": {...}, "gripper_B": {...}}],
///                  "joint_path": [[7] per goal], "jlwki": [per goal],
///                  "r_reach", "r_manip", "objective",
///                  "reach": {"start_arm_angles_deg": [4], "travel_m", "duration_s", "effort"} (held only),
///                  "breakdown": {"torque_cost", "stretch_excess_m", "stretch_anchor_m": [3] | null,
///                                "r_reach_optimizing", "r_manip_optimizing", "objective_optimizing"},
///                  "grid": {"points", "feasible", "rejected": {check: count}}, "seeds_deg": [[4]],
///                  "evaluations": {"arm", "robot"}, "seconds": {"grid", "optimize", "refine"} }],
///   "seconds": {"total": …} }
/// ```
/// `subtasks` lists the chosen sequence's subtasks in order (empty when no plan is feasible).
/// A held sleeve's subtask (`<arm>_forearm_held`, dressing/held_sleeve.hpp) has one goal, the held
/// pose, and records the person's `reach` into it (where the arm starts, the fist's travel, the
/// time, the effort). `assistance` is written when the profile's is not "pull": the profile's
/// choice, which way the chosen sequence takes, and the best score of the sequences that only
/// pull and of those that hold a sleeve out (null: none feasible).
/// `robot` names the robot: the built-in PR2 (file_hash null) or a robot file's (its name and
/// hash), its mount and the joints of joint_path; a plan without it was made for the built-in
/// PR2. `garment` names the garment likewise: the built-in hospital gown (file_hash null) or a
/// garment file's; a plan without it was made for the built-in gown. Per subtask, `robot` is the robot level's
/// configuration (x, y, θ, lift; 0 where the mount searches nothing) and base_W the base link's pose it gives (the
/// PR2's base_footprint). Poses: positions in metres, unit quaternions (w, x, y, z); tool_W the sleeve's tool frame in
/// W, gripper_W / gripper_B the robot's tool link (the PR2's r_gripper_tool_frame) in W and in the base link.
/// joint_path: the arm's joints [rad] (robot.joints; the PR2's 7, shoulder pan … wrist roll) at each goal, the lift
/// (the PR2's torso) at `spine_m`.

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/version.hpp"
#include "toorad/dressing/executable_plan.hpp"
#include "toorad/dressing/plan.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/io/profile_json.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

namespace detail {
inline nlohmann::ordered_json pose_json(const Iso3<double>& X) {
  const Eigen::Quaterniond q(X.linear());
  const Vec<double, 3>& p = X.translation();
  return nlohmann::ordered_json{{"p_m", {p.x(), p.y(), p.z()}}, {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
template <class V>
nlohmann::ordered_json vector_json(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
inline nlohmann::ordered_json sequence_json(const std::vector<Subtask>& s) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Subtask& t : s) a.push_back(to_string(t));
  return a;
}
}  // namespace detail

/// What plan.json records besides the plan itself.
struct PlanFileInfo {
  std::string profile;                                   ///< profile name
  std::string profile_hash;                              ///< profile_hash() of it
  PlanRobot robot;                                       ///< the robot planned for (default: the built-in PR2)
  PlanGarment garment = {};                              ///< the garment planned for (default: the built-in gown)
  std::vector<Side> dress = {Side::Left, Side::Right};   ///< the arms the robot was to dress (PlannerProblem::dress)
  AssistanceChoice assistance = AssistanceChoice::Pull;  ///< the profile's (written when not pull)
};

namespace detail {
inline nlohmann::ordered_json mount_json(const RobotMounting& m) {
  nlohmann::ordered_json j{{"type", to_string(m.type)}};
  if (m.type == RobotMount::Fixed) j["pose"] = pose_json(m.X_WB);
  else j["height_m"] = m.height_m;
  return j;
}
}  // namespace detail

/// plan.json for `plan` (see the file comment).
/// Allocation: the document. Complexity: O(goals).
inline nlohmann::ordered_json write_plan(const Plan& plan, const PlanFileInfo& info) {
  using nlohmann::ordered_json;
  constexpr double kDeg = 180 / kPi;
  ordered_json j;
  j["toorad_plan"] = 1;
  j["toorad_version"] = kVersion;
  j["profile"] = info.profile;
  j["profile_hash"] = info.profile_hash;
  j["budget"] = plan.budget;
  j["seed"] = plan.seed;
  ordered_json dress = ordered_json::array();
  for (Side side : info.dress) dress.push_back(to_string(side));
  j["dress"] = dress;
  j["robot"] =
      ordered_json{{"name", info.robot.name},
                   {"file_hash", info.robot.builtin_pr2() ? ordered_json(nullptr) : ordered_json(info.robot.file_hash)},
                   {"mount", detail::mount_json(info.robot.mount)},
                   {"joints", info.robot.joints}};
  j["garment"] = ordered_json{
      {"name", info.garment.name},
      {"file_hash", info.garment.builtin_gown() ? ordered_json(nullptr) : ordered_json(info.garment.file_hash)}};
  j["feasible"] = plan.feasible();
  std::string reason;
  if (!plan.feasible()) {
    for (const SequencePlan& s : plan.sequences) reason += (reason.empty() ? "" : "; ") + s.reason;
  }
  j["reason"] = reason;
  const SequencePlan* best = plan.feasible() ? &plan.sequences[static_cast<std::size_t>(plan.best)] : nullptr;
  j["sequence"] = best ? detail::sequence_json(best->subtasks) : ordered_json::array();
  j["objective"] = best ? ordered_json(best->score) : ordered_json(nullptr);
  ordered_json candidates = ordered_json::array();
  for (const SequencePlan& s : plan.sequences)
    candidates.push_back(ordered_json{{"sequence", detail::sequence_json(s.subtasks)},
                                      {"feasible", s.feasible},
                                      {"score", s.feasible ? ordered_json(s.score) : ordered_json(nullptr)},
                                      {"reason", s.reason}});
  j["candidates"] = candidates;
  if (info.assistance != AssistanceChoice::Pull) {  // which way won, and each way's best score
    auto holds = [](const SequencePlan& s) {
      for (const Subtask& t : s.subtasks)
        if (t.assistance == Assistance::HoldOut) return true;
      return false;
    };
    ordered_json best_of[2] = {nullptr, nullptr};  // pull only, holding out
    for (const SequencePlan& s : plan.sequences) {
      ordered_json& b = best_of[holds(s) ? 1 : 0];
      if (s.feasible && (b.is_null() || s.score > b.get<double>())) b = s.score;
    }
    j["assistance"] = ordered_json{{"profile", to_string(info.assistance)},
                                   {"chosen", best ? ordered_json(holds(*best) ? "hold_out" : "pull") : nullptr},
                                   {"best_pull", best_of[0]},
                                   {"best_hold_out", best_of[1]}};
  }
  ordered_json subtasks = ordered_json::array();
  if (best) {
    for (int index : best->plans) {
      const SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
      ordered_json t;
      t["name"] = to_string(s.subtask);
      t["arm"] = to_string(s.subtask.side);
      t["subtask"] = to_string(s.subtask.kind);
      t["arm_angles_deg"] = detail::vector_json((s.best.a.coeffs() * kDeg).eval());
      t["arm_angles_rad"] = detail::vector_json(s.best.a.coeffs());
      const RobotBasePose<double>& c = s.refined.config;
      t["robot"] = ordered_json{{"x_m", c[0]}, {"y_m", c[1]}, {"theta_rad", c[2]}, {"spine_m", c[3]}};
      const Iso3<double> X_WB = info.robot.mount.base_pose(c);
      t["base_W"] = detail::pose_json(X_WB);
      const Iso3<double> X_BW = X_WB.inverse();
      ordered_json goals = ordered_json::array();
      for (std::size_t g = 0; g < s.tool_goals.size(); ++g)
        goals.push_back(ordered_json{{"tool_W", detail::pose_json(s.tool_goals[g])},
                                     {"gripper_W", detail::pose_json(s.gripper_goals[g].X_WG)},
                                     {"gripper_B", detail::pose_json(X_BW * s.gripper_goals[g].X_WG)}});
      t["goals"] = goals;
      ordered_json path = ordered_json::array();
      for (const ChainConfig<double>& q : s.joint_path) path.push_back(detail::vector_json(q));
      t["joint_path"] = path;
      t["jlwki"] = s.path_values;
      t["r_reach"] = s.refined.score.reach;
      t["r_manip"] = s.refined.score.manipulability;
      t["objective"] = s.objective;
      if (s.reach) {
        t["reach"] =
            ordered_json{{"start_arm_angles_deg", detail::vector_json((s.reach->start.coeffs() * kDeg).eval())},
                         {"travel_m", s.reach->travel_m},
                         {"duration_s", s.reach->duration_s},
                         {"effort", s.reach->effort}};
      }
      t["breakdown"] = ordered_json{
          {"torque_cost", s.best.human.torque_cost},
          {"stretch_excess_m", s.best.human.stretch_excess},
          {"stretch_anchor_m", s.stretch_anchor ? detail::vector_json(*s.stretch_anchor) : ordered_json(nullptr)},
          {"r_reach_optimizing", s.best.robot.score.reach},
          {"r_manip_optimizing", s.best.robot.score.manipulability},
          {"objective_optimizing", s.best.objective},
          {"refined_rank", s.refined_rank}};
      ordered_json rejected;
      for (int k = 1; k < kArmCheckCount; ++k)
        rejected[to_string(static_cast<ArmCheck>(k))] = s.grid_rejected[static_cast<std::size_t>(k)];
      t["grid"] = ordered_json{{"points", s.grid_points}, {"feasible", s.grid_feasible}, {"rejected", rejected}};
      ordered_json seeds = ordered_json::array();
      for (const ArmAngles<double>& a : s.seeds) seeds.push_back(detail::vector_json((a.coeffs() * kDeg).eval()));
      t["seeds_deg"] = seeds;
      t["evaluations"] = ordered_json{{"arm", s.arm_evaluations}, {"robot", s.robot_evaluations}};
      t["seconds"] =
          ordered_json{{"grid", s.seconds_grid}, {"optimize", s.seconds_optimize}, {"refine", s.seconds_refine}};
      subtasks.push_back(t);
    }
  }
  j["subtasks"] = subtasks;
  j["seconds"] = ordered_json{{"total", plan.seconds}};
  return j;
}

namespace detail {
/// plan.json's `robot` (see the file comment).
inline PlanRobot read_plan_robot(const JsonReader& r) {
  r.expect_object({"name", "file_hash", "mount", "joints"});
  PlanRobot robot;
  robot.name = r.at("name").string(256);
  robot.file_hash = r.at("file_hash").node().is_null() ? std::string() : r.at("file_hash").string(64);
  const JsonReader m = r.at("mount");
  m.expect_object({"type", "height_m", "pose"});
  const std::string type = m.at("type").string();
  if (type == "fixed") {
    robot.mount.type = RobotMount::Fixed;
    robot.mount.X_WB = m.at("pose").pose();
  } else if (type == "mobile" || type == "stand") {
    robot.mount.type = type == "mobile" ? RobotMount::Mobile : RobotMount::Stand;
    robot.mount.height_m = m.at("height_m").number({0, 3});
  } else {
    m.at("type").fail("'" + type + "': must be mobile, stand or fixed");
  }
  const JsonReader joints = r.at("joints");
  robot.joints.clear();
  for (std::size_t i = 0; i < joints.array(6, 7); ++i) robot.joints.push_back(joints.element(i).string(256));
  if (robot.builtin_pr2() && robot.joints != PlanRobot::builtin_pr2_joints())
    joints.fail("are not the built-in PR2's right-arm joints (a robot file's plan has its file_hash)");
  return robot;
}

/// plan.json's `garment` (see the file comment).
inline PlanGarment read_plan_garment(const JsonReader& r) {
  r.expect_object({"name", "file_hash"});
  PlanGarment garment;
  garment.name = r.at("name").string(200);
  garment.file_hash = r.at("file_hash").node().is_null() ? std::string() : r.at("file_hash").string(64);
  return garment;
}
}  // namespace detail

/// Reads and validates plan.json text: the format version, the types, sizes and finiteness of
/// every field the executor uses, unit quaternions, one joint vector of the robot's joint count
/// (7 for the built-in PR2) per goal in a feasible plan,
/// that `subtasks` follows `sequence` (and each subtask's `arm` and `subtask` its `name`, and its
/// `jlwki` has at most one value per joint vector), and no
/// key the format does not have, at the root, in a subtask, its robot, goals and poses.
/// `document` names the text in messages (the file's path).
/// @throws InvalidArgument "<document>: <JSON path>: <what is wrong>".
inline ExecutablePlan parse_plan(const std::string& text, const std::string& document = "plan") {
  const nlohmann::json json = detail::parse_json_text(text, document);
  const detail::JsonReader root(json, document);
  root.expect_object({"toorad_plan", "toorad_version", "profile", "profile_hash", "budget", "seed", "dress", "robot",
                      "garment", "feasible", "reason", "sequence", "objective", "candidates", "assistance", "subtasks",
                      "seconds"});
  if (root.at("toorad_plan").number() != 1) root.at("toorad_plan").fail("only format 1 is known");
  ExecutablePlan f;
  f.profile = root.at("profile").string();
  f.profile_hash = root.at("profile_hash").string();
  f.budget = root.at("budget").string();
  f.seed = root.at("seed").unsigned_integer();
  if (root.has("dress")) f.dress = detail::read_arms(root.at("dress"));
  if (root.has("robot")) f.robot = detail::read_plan_robot(root.at("robot"));
  if (root.has("garment")) f.garment = detail::read_plan_garment(root.at("garment"));
  if (root.has("assistance")) {  // a record for people; checked, not used
    const detail::JsonReader a = root.at("assistance");
    a.expect_object({"profile", "chosen", "best_pull", "best_hold_out"});
    const std::string choice = a.at("profile").string(16);
    if (!parse_assistance_choice(choice)) a.at("profile").fail("'" + choice + "': must be pull, hold_out or either");
  }
  f.feasible = root.at("feasible").boolean();
  const detail::JsonReader seq = root.at("sequence");
  const std::size_t n = seq.array(f.feasible ? 1 : 0, 16);
  for (std::size_t i = 0; i < n; ++i) f.sequence.push_back(detail::read_subtask(seq.element(i)));
  const detail::JsonReader subs = root.at("subtasks");
  subs.array(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const detail::JsonReader s = subs.element(i);
    s.expect_object({"name", "arm", "subtask", "arm_angles_deg", "arm_angles_rad", "robot", "base_W", "goals",
                     "joint_path", "jlwki", "r_reach", "r_manip", "objective", "reach", "breakdown", "grid",
                     "seeds_deg", "evaluations", "seconds"});
    ExecutableSubtask t;
    t.subtask = detail::read_subtask(s.at("name"));
    if (t.subtask != f.sequence[i])
      s.at("name").fail("is " + to_string(t.subtask) + " but sequence[" + std::to_string(i) + "] is " +
                        to_string(f.sequence[i]));
    // The fields that repeat the name must agree with it (a hand edit of one of them is a mistake).
    if (s.has("arm") && s.at("arm").string() != to_string(t.subtask.side))
      s.at("arm").fail("is '" + s.at("arm").string() + "' but name is " + to_string(t.subtask));
    if (s.has("subtask") && s.at("subtask").string() != to_string(t.subtask.kind))
      s.at("subtask").fail("is '" + s.at("subtask").string() + "' but name is " + to_string(t.subtask));
    t.a = ArmAngles<double>(s.at("arm_angles_rad").vec<4>());
    const detail::JsonReader r = s.at("robot");
    r.expect_object({"x_m", "y_m", "theta_rad", "spine_m"});
    t.robot = RobotBasePose<double>(r.at("x_m").number(), r.at("y_m").number(), r.at("theta_rad").number(),
                                    r.at("spine_m").number());
    const detail::JsonReader goals = s.at("goals");
    const std::size_t g = goals.array(1, 100);
    for (std::size_t k = 0; k < g; ++k) {
      goals.element(k).expect_object({"tool_W", "gripper_W", "gripper_B"});
      t.gripper_W.push_back(goals.element(k).at("gripper_W").pose());
    }
    const detail::JsonReader path = s.at("joint_path");
    path.array(f.feasible ? g : 0, g);
    for (std::size_t k = 0; k < path.array(0, g); ++k) {
      const detail::JsonReader q = path.element(k);
      const std::size_t joints = f.robot.joints.size();
      q.array(joints, joints);
      ChainConfig<double> v(static_cast<Eigen::Index>(joints));
      for (std::size_t j = 0; j < joints; ++j) v[static_cast<Eigen::Index>(j)] = q.element(j).number();
      t.joint_path.push_back(v);
    }
    // Not read, but bounded like what it describes: one JLWKI value per joint vector.
    if (s.has("jlwki")) s.at("jlwki").array(0, t.joint_path.size());
    t.r_reach = s.at("r_reach").number();
    t.r_manip = s.at("r_manip").number();
    t.objective = s.at("objective").number();
    const bool held = t.subtask.assistance == Assistance::HoldOut;
    if (held != s.has("reach"))
      s.fail(held ? "reach: missing (a held sleeve's subtask records the person's reach)"
                  : "reach: only a held sleeve's subtask (<arm>_forearm_held) has one");
    if (held) {
      const detail::JsonReader reach = s.at("reach");
      reach.expect_object({"start_arm_angles_deg", "travel_m", "duration_s", "effort"});
      PlannedReach planned;
      planned.start = ArmAngles<double>(reach.at("start_arm_angles_deg").vec<4>() * (kPi / 180));
      planned.travel_m = reach.at("travel_m").number({0, 2});
      planned.duration_s = reach.at("duration_s").number({1e-3, 600});
      planned.effort = reach.at("effort").number({0, 1});
      t.reach = planned;
    }
    f.subtasks.push_back(std::move(t));
  }
  return f;
}

/// The largest plan.json load_plan reads: 40 times a `paper` plan (~100 kB), so that a hostile
/// file cannot make the reader's document tree take gigabytes.
inline constexpr std::size_t kMaxPlanBytes = std::size_t(4) << 20;

/// Reads a plan.json file (see parse_plan); messages name the file.
/// @throws InvalidArgument also for a file larger than kMaxPlanBytes (found while reading).
inline ExecutablePlan load_plan(const std::string& path) {
  return parse_plan(detail::read_text_file(path, "plan", kMaxPlanBytes), path);
}

}  // namespace toorad
