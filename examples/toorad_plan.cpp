// The main job: plans robot-assisted dressing for one person.
//
//   toorad_plan [--profile P.json] [--budget paper|fast] [--threads N] [--seed S] [--out DIR]
//               [--maps DIR | --no-maps] [--views front,side,top]
//
// Without arguments: the built-in 50th-percentile profile, the `fast` budget, the shipped sleeve
// maps (examples/data/feasibility/), output in the current directory: plan.json, plan.svg and
// plan_<subtask>.svg per subtask of the chosen sequence, each with the views --views names (default
// all three; pictures of an earlier plan in the folder are removed). Prints a short summary. Exit
// codes: 0 a plan, 2 bad input (an --out that cannot be written is found before planning), 3 no
// feasible plan (the reason is printed).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <toorad/body/subtask.hpp>
#include <toorad/core/check.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/progress.hpp>
#include <toorad/dressing/planner.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/io/sleeve_maps.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_plan.hpp>

#include "cli.hpp"

#ifndef TOORAD_FEASIBILITY_DATA_DIR
#define TOORAD_FEASIBILITY_DATA_DIR "examples/data/feasibility"
#endif

namespace {

using toorad_examples::write_file;

struct Arguments {
  std::string profile;
  std::string budget = "fast";
  int threads = 0;
  std::uint64_t seed = 1234;
  std::string out = ".";
  std::string maps = TOORAD_FEASIBILITY_DATA_DIR;
  bool use_maps = true;
  std::array<bool, 3> views = {true, true, true};  ///< front, side, top
};

/// "front,top" → {true, false, true}; each name once, at least one.
std::array<bool, 3> parse_views(const std::string& list) {
  static constexpr const char* kNames[3] = {"front", "side", "top"};
  std::array<bool, 3> views = {false, false, false};
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = list.find(',', start);
    const std::string name = list.substr(start, end == std::string::npos ? std::string::npos : end - start);
    int found = -1;
    for (int v = 0; v < 3; ++v)
      if (name == kNames[v]) found = v;
    if (found < 0 || views[static_cast<std::size_t>(found)])
      throw toorad::InvalidArgument("--views '" + list + "': must name front, side or top, each at most once");
    views[static_cast<std::size_t>(found)] = true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return views;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    auto next = [&] { return toorad_examples::option_value(argc, argv, i); };
    auto integer = [&](long long lo, long long hi) { return toorad_examples::parse_integer(arg, next(), lo, hi); };
    if (arg == "--profile") {
      a.profile = next();
    } else if (arg == "--budget") {
      a.budget = next();
      if (a.budget != "paper" && a.budget != "fast")
        throw toorad::InvalidArgument("--budget '" + a.budget + "': must be paper or fast");
    } else if (arg == "--threads") {
      a.threads = static_cast<int>(integer(0, 1024));
    } else if (arg == "--seed") {
      a.seed = static_cast<std::uint64_t>(integer(0, 1LL << 62));
    } else if (arg == "--out") {
      a.out = next();
    } else if (arg == "--maps") {
      a.maps = next();
    } else if (arg == "--no-maps") {
      a.use_maps = false;
    } else if (arg == "--views") {
      a.views = parse_views(next());
    } else if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: toorad_plan [--profile P.json] [--budget paper|fast] [--threads N] [--seed S] [--out DIR]\n"
          "                   [--maps DIR | --no-maps] [--views front,side,top]\n");
      std::exit(0);
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (seen.count("--maps") && !a.use_maps) throw toorad::InvalidArgument("--maps: not with --no-maps");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  toorad::Profile profile;
  toorad::PlannerProblem problem;
  try {
    args = parse(argc, argv);
    profile = args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile);
    problem = toorad::planner_problem(profile);
    if (args.use_maps) {
      const toorad::SleeveMapsResult loaded = toorad::load_sleeve_maps(args.maps, profile);
      for (const std::string& note : loaded.notes) std::fprintf(stderr, "toorad_plan: note: %s\n", note.c_str());
      problem.sleeve_maps = loaded.maps;
    }
    // The folder takes the new files, overwrites no input, and keeps no picture of an old plan.
    toorad_examples::prepare_output_dir("--out", args.out, {"plan.json", "plan.svg"}, "plan", ".svg", {args.profile});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    return 2;
  }
  toorad::PlannerOptions budget =
      args.budget == "paper" ? toorad::PlannerOptions::paper() : toorad::PlannerOptions::fast();
  budget.arm_seed = args.seed;

  toorad::ThreadPool pool(args.threads);
  std::fprintf(stderr, "toorad_plan: %s, budget %s, %zu candidate sequences, %d threads\n",
               toorad::detail::printable(profile.name).c_str(), budget.name.c_str(), problem.sequences.size(),
               pool.size());
  toorad::Plan plan;
  try {
    plan = toorad::plan_dressing(problem, budget, &pool, toorad_examples::print_progress);
  } catch (const toorad::InvalidArgument& e) {  // a problem the profile poses (a grid too large)
    std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    return 2;
  }

  try {
    const toorad::PlanFileInfo info{profile.name, toorad::profile_hash(profile)};
    write_file(args.out + "/plan.json", toorad::write_plan(plan, info).dump(2) + "\n");
    if (plan.feasible()) {
      toorad::SvgOptions svg;
      svg.views = args.views;
      write_file(args.out + "/plan.svg",
                 toorad::render_svg(toorad::plan_scene(problem.human, problem.wheelchair, problem.robot, plan), svg));
      for (int index : plan.sequences[static_cast<std::size_t>(plan.best)].plans) {
        const toorad::SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
        write_file(
            args.out + "/plan_" + toorad::to_string(s.subtask) + ".svg",
            toorad::render_svg(toorad::subtask_plan_scene(problem.human, problem.wheelchair, problem.robot, s), svg));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    return 1;
  }

  constexpr double kDeg = 180 / toorad::kPi;
  for (const toorad::SequencePlan& s : plan.sequences) {
    std::printf("candidate");
    for (const toorad::Subtask& t : s.subtasks) std::printf(" %s", toorad::to_string(t).c_str());
    if (s.feasible) std::printf(": score %.3f\n", s.score);
    else std::printf(": infeasible (%s)\n", s.reason.c_str());
  }
  if (!plan.feasible()) {
    std::fprintf(stderr, "toorad_plan: no feasible plan:");
    for (const toorad::SequencePlan& s : plan.sequences) std::fprintf(stderr, " [%s]", s.reason.c_str());
    std::fprintf(stderr, "\n");
    std::printf("no feasible plan (%.1f s); wrote %s/plan.json\n", plan.seconds, args.out.c_str());
    return 3;
  }
  const toorad::SequencePlan& best = plan.sequences[static_cast<std::size_t>(plan.best)];
  std::printf("plan:");
  for (const toorad::Subtask& t : best.subtasks) std::printf(" %s", toorad::to_string(t).c_str());
  std::printf(" (score %.3f)\n", best.score);
  for (int index : best.plans) {
    const toorad::SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
    std::printf(
        "  %-15s arm (%.1f, %.1f, %.1f, %.1f) deg; PR2 at (%.2f, %.2f) m, %.0f deg, spine %.3f m; "
        "R_reach %.2f, R_manip %.3f, F %.3f; %.1f + %.1f + %.1f s\n",
        toorad::to_string(s.subtask).c_str(), s.best.a[0] * kDeg, s.best.a[1] * kDeg, s.best.a[2] * kDeg,
        s.best.a[3] * kDeg, s.refined.config[0], s.refined.config[1], s.refined.config[2] * kDeg, s.refined.config[3],
        s.refined.score.reach, s.refined.score.manipulability, s.objective, s.seconds_grid, s.seconds_optimize,
        s.seconds_refine);
  }
  std::printf("planned in %.1f s; wrote %s/plan.json, plan.svg\n", plan.seconds, args.out.c_str());
  return 0;
}
