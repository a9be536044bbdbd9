// Runs a plan on the mock robot: every subtask of plan.json, with the person's arm moving as asked
// and the faults of a fault file, under the 20 Hz dressing executor and its safety supervisor.
//
//   toorad_execute --plan plan.json [--profile P.json] [--robot R.json] [--garment G.json]
//                  [--motion still|drift|tremor|jerks|step] [--faults FILE] [--seed S]
//                  [--cloth [--sleeve-svg DIR]] [--report FILE] [--trace FILE] [--plot FILE]
//
// The person is the plan's profile (the built-in 50th-percentile one unless --profile names the
// profile the plan was made for; its hash must match the plan's). The robot is the plan's: the
// built-in PR2, or with --robot the robot file the plan was made with (its hash must match the
// plan's; needs a build with toorad::urdf). The garment is the plan's too: the built-in hospital
// gown, or with --garment the garment file the plan was made with (its hash must match the plan's).
// The plan is checked against that garment's path (its tool height). --cloth simulates the
// garment's sleeve in the loop (its force is what the F/T measures; each subtask ends with the
// sleeve's verdict) and --sleeve-svg draws each subtask's sleeve at its end
// (DIR/sleeve-<n>-<subtask>.svg). Prints one line per subtask; --report writes the report as JSON,
// --trace every tick as CSV, --plot distance and force over time as SVG.
// Exit codes: 0 every subtask succeeded, 1 a subtask stopped safely, 2 bad input.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toorad/control/chain_arm.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/control/plan_validation.hpp>
#include <toorad/control/pr2_arm.hpp>
#include <toorad/control/robot_arm.hpp>
#include <toorad/core/check.hpp>
#include <toorad/dressing/executable_plan.hpp>
#include <toorad/dressing/garment.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/execution_json.hpp>
#include <toorad/io/garment_json.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/viz/svg_execution.hpp>
#include <toorad/viz/svg_sleeve_state.hpp>

#ifdef TOORAD_EXECUTE_WITH_URDF
#include <toorad/urdf/robot_file.hpp>
#endif

#include "cli.hpp"

namespace {

std::string sleeve_svg_name(const toorad::ExecutablePlan& plan, std::size_t i) {
  std::string name = toorad::to_string(plan.subtasks[i].subtask);
  for (char& c : name)
    if (c == ' ' || c == '_') c = '-';
  return "sleeve-" + std::to_string(i + 1) + "-" + name + ".svg";
}

struct Arguments {
  std::string plan, profile, robot, garment, faults, report, trace, plot, sleeve_svg;
  std::string motion = "still";
  bool cloth = false;
  std::uint64_t seed = 1;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    auto next = [&] { return toorad_examples::option_value(argc, argv, i); };
    if (arg == "--plan") {
      a.plan = next();
    } else if (arg == "--profile") {
      a.profile = next();
    } else if (arg == "--robot") {
      a.robot = next();
    } else if (arg == "--garment") {
      a.garment = next();
    } else if (arg == "--motion") {
      a.motion = next();
      toorad::parse_person_motion_kind(a.motion);
    } else if (arg == "--faults") {
      a.faults = next();
    } else if (arg == "--seed") {
      a.seed = static_cast<std::uint64_t>(toorad_examples::parse_integer(arg, next(), 0, 1LL << 62));
    } else if (arg == "--cloth") {
      a.cloth = true;
    } else if (arg == "--sleeve-svg") {
      a.sleeve_svg = next();
    } else if (arg == "--report") {
      a.report = next();
    } else if (arg == "--trace") {
      a.trace = next();
    } else if (arg == "--plot") {
      a.plot = next();
    } else if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: toorad_execute --plan plan.json [--profile P.json] [--robot R.json] [--garment G.json]\n"
          "                      [--motion still|drift|tremor|jerks|step] [--faults FILE] [--seed S]\n"
          "                      [--cloth [--sleeve-svg DIR]] [--report FILE] [--trace FILE] [--plot FILE]\n");
      std::exit(0);
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.plan.empty()) throw toorad::InvalidArgument("--plan: missing (see --help)");
  if (!a.sleeve_svg.empty() && !a.cloth) throw toorad::InvalidArgument("--sleeve-svg: draws the cloth; add --cloth");
  // Every output writable, before the run; none an input or another output.
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--report", &a.report}, {"--trace", &a.trace}, {"--plot", &a.plot}};
  for (const auto& [option, path] : outputs) {
    if (path->empty()) continue;
    std::vector<std::string> others;
    for (const auto& other : outputs)
      if (other.second != path) others.push_back(*other.second);
    toorad_examples::check_output_file(option, *path, {a.plan, a.profile, a.robot, a.garment, a.faults}, others);
  }
  return a;
}

/// The plan's garment: the built-in hospital gown (no --garment), or the garment file of --garment,
/// which must be the one the plan was made with.
toorad::Garment plan_garment(const toorad::ExecutablePlan& plan, const std::string& path) {
  const std::string planned = plan.garment.builtin_gown() ? std::string("the built-in hospital gown (drop --garment)")
                                                          : "garment '" + toorad::detail::printable(plan.garment.name) +
                                                                "' (hash " + plan.garment.file_hash + ")";
  if (path.empty()) {
    if (!plan.garment.builtin_gown())
      throw toorad::InvalidArgument("the plan was made for " + planned + ": pass it with --garment");
    return toorad::Garment{};
  }
  const toorad::GarmentFile file = toorad::load_garment_file(path);
  if (file.file_hash != plan.garment.file_hash)
    throw toorad::InvalidArgument("--garment " + path + ": the plan was made for " + planned + ", not '" +
                                  toorad::detail::printable(file.garment.name) + "' (hash " + file.file_hash + ")");
  return file.garment;
}

/// The plan's robot: the built-in PR2 (no --robot), or the robot file of --robot, which must be the
/// one the plan was made with.
std::unique_ptr<toorad::RobotArm> plan_robot(const toorad::ExecutablePlan& plan, const std::string& path,
                                             const toorad::Pr2Model<double>& pr2) {
  if (path.empty()) {
    if (!plan.robot.builtin_pr2())
      throw toorad::InvalidArgument("the plan was made for the robot file of robot '" +
                                    toorad::detail::printable(plan.robot.name) + "' (hash " + plan.robot.file_hash +
                                    "): pass it with --robot");
    return std::make_unique<toorad::Pr2Arm>(pr2);
  }
#ifdef TOORAD_EXECUTE_WITH_URDF
  const toorad::RobotDescription d = toorad::load_robot_file(path);
  if (d.file_hash != plan.robot.file_hash)
    throw toorad::InvalidArgument("--robot " + path + ": the plan was made for " +
                                  (plan.robot.builtin_pr2() ? std::string("the built-in PR2 (drop --robot)")
                                                            : "robot '" + toorad::detail::printable(plan.robot.name) +
                                                                  "' (hash " + plan.robot.file_hash + ")") +
                                  ", not '" + toorad::detail::printable(d.name) + "' (hash " + d.file_hash + ")");
  return std::make_unique<toorad::ChainArm>(toorad::chain_robot(d));
#else
  (void)pr2;
  throw toorad::InvalidArgument("--robot " + path + ": this build has no URDF support (toorad::urdf)");
#endif
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  toorad::ExecutablePlan plan;
  toorad::Profile profile;
  toorad::ExecutionOptions settings;
  std::unique_ptr<toorad::RobotArm> robot;
  toorad::Garment garment;
  try {
    args = parse(argc, argv);
    plan = toorad::load_plan(args.plan);
    profile = args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile);
    const std::string hash = toorad::profile_hash(profile);
    if (hash != plan.profile_hash)
      throw toorad::InvalidArgument("the plan was made for profile '" + plan.profile + "' (hash " + plan.profile_hash +
                                    "), not '" + profile.name + "' (hash " + hash + "): pass it with --profile");
    if (!plan.feasible || plan.subtasks.empty())
      throw toorad::InvalidArgument("'" + args.plan + "' holds no feasible plan: nothing to execute");
    robot = plan_robot(plan, args.robot, toorad::Pr2Model<double>{});
    garment = plan_garment(plan, args.garment);
    toorad::PlanCheckOptions checks;
    checks.policy = toorad::garment_checks(garment).policy;  // the garment's tool height
    toorad::validate_executable_plan(plan, profile, *robot, args.plan, checks);
    settings.motion.kind = toorad::parse_person_motion_kind(args.motion);
    if (!args.faults.empty()) settings.faults = toorad::load_fault_plan(args.faults);
    settings.seed = args.seed;
    if (!args.sleeve_svg.empty()) {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < plan.subtasks.size(); ++i) names.push_back(sleeve_svg_name(plan, i));
      toorad_examples::prepare_output_dir(
          "--sleeve-svg", args.sleeve_svg, names, "sleeve-", ".svg",
          {args.plan, args.profile, args.robot, args.garment, args.faults, args.report, args.trace, args.plot});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toorad_execute: %s\n", e.what());
    return 2;
  }

  const toorad::PlannerProblem problem = toorad::planner_problem(profile);
  toorad::MockRobotOptions mock_options;
  if (args.cloth) {
    mock_options.sleeve = toorad::MockSleeveOptions{};
    mock_options.sleeve->sleeve = garment.sleeve;
  }
  toorad::MockRobot mock(*robot, problem.human, problem.wheelchair, mock_options);
  auto executor = std::make_unique<toorad::DressingExecutor>(*robot);
  std::vector<std::vector<toorad::TickRecord>> traces;
  const bool keep_traces = !args.trace.empty() || !args.plot.empty();
  std::printf("toorad_execute: %s (%s), motion %s, %d fault(s), seed %llu\n",
              toorad::detail::printable(args.plan).c_str(), toorad::detail::printable(plan.profile).c_str(),
              args.motion.c_str(), settings.faults.size(), static_cast<unsigned long long>(args.seed));
  try {
    const toorad::ExecutionResult report =
        toorad::execute_plan(plan, mock, *executor, settings, keep_traces ? &traces : nullptr);
    for (const toorad::ExecutedSubtask& run : report.subtasks) {
      const toorad::SubtaskResult& r = run.report;
      char distance[64] = "-";
      if (std::isfinite(r.min_distance_m))
        std::snprintf(distance, sizeof distance, "%.1f-%.1f cm", r.min_distance_m * 100, r.max_distance_m * 100);
      std::printf("  %-16s %-8s %-22s %5.1f s (tracking %5.1f s)  goals %d/%d  peak %5.2f N  distance %s%s%s\n",
                  toorad::to_string(run.subtask).c_str(), r.success ? "success" : "stopped",
                  toorad::to_string(r.status), r.duration_s, r.tracking_s, r.goals_reached, r.goal_count,
                  r.peak_force_n, distance, run.cloth ? "  sleeve " : "",
                  run.cloth ? toorad::to_string(run.cloth->verdict.outcome) : "");
      for (const toorad::ExecutorRecovery& a : r.recoveries)
        std::printf("    IK failure at goal %d (%.2f s): recovered by %s (joints moved %.2f rad)\n", a.goal, a.t_s,
                    toorad::to_string(a.by), a.joint_change_rad);
    }
    for (std::size_t i = 0; i < report.subtasks.size() && !args.sleeve_svg.empty(); ++i)
      toorad_examples::write_file(args.sleeve_svg + "/" + sleeve_svg_name(plan, i),
                                  toorad::executed_sleeve_svg(problem.human, report.subtasks[i].subtask,
                                                              mock.sleeve()->sleeve(), *report.subtasks[i].cloth));
    if (report.arms_dressed) std::printf("sleeves: %d of %d arm(s) dressed\n", *report.arms_dressed, report.arms);
    if (!args.report.empty())
      toorad_examples::write_file(
          args.report, toorad::write_execution_report(report, {plan.profile, args.motion, args.seed}).dump(2) + "\n");
    if (!args.trace.empty()) {
      std::ofstream out(args.trace, std::ios::binary | std::ios::trunc);
      out << toorad::kTraceCsvHeader << '\n';
      for (std::size_t i = 0; i < report.subtasks.size(); ++i)
        toorad::write_trace_csv(out, report.subtasks[i].subtask, traces[i]);
      if (!out.good()) throw std::runtime_error("cannot write '" + args.trace + "'");
    }
    if (!args.plot.empty()) {
      std::vector<toorad::ExecutionPlotRow> rows;
      for (std::size_t i = 0; i < report.subtasks.size(); ++i)
        rows.push_back({report.subtasks[i].subtask, &traces[i], report.subtasks[i].report});
      toorad::ExecutionPlotOptions plot;
      plot.distance_target_m = executor->options().distance_target_m;
      plot.force_limit_n = executor->options().force_limit_n;
      toorad_examples::write_file(args.plot, toorad::execution_plot_svg(rows, plot));
    }
    std::printf("%s: %s\n", report.success ? "all subtasks succeeded" : "stopped", toorad::to_string(report.status));
    return report.success ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toorad_execute: %s\n", e.what());
    return 2;
  }
}
