// The main job: plans robot-assisted dressing for one person.
//
//   toorad_plan [--profile P.json] [--robot R.json] [--garment G.json] [--dress left|right] [--alternate]
//               [--budget paper|fast] [--threads N] [--seed S] [--out DIR]
//               [--maps DIR | --no-maps | --personalize] [--views front,side,top]
//
// Without arguments: the built-in 50th-percentile profile, the built-in PR2, the hospital gown, the
// `fast` budget, the shipped sleeve maps (examples/data/feasibility/), output in the current
// directory: plan.json, plan.svg and plan_<subtask>.svg per subtask of the chosen sequence, each
// with the views --views names (default all three; pictures of an earlier plan in the folder are
// removed). --robot plans for the robot of a robot file (docs/robots.md; needs a build with
// toorad::urdf). --garment plans for the garment of a garment file (docs/garments.md): its tool
// height and stretch limits, and the sleeve maps of its `sleeve_maps` folder unless --maps,
// --no-maps or --personalize says otherwise (maps of another garment are refused). --dress names
// the one arm the robot dresses (the other's sleeve is on already): the profile's sequences keep
// that arm's subtasks. --alternate adds the sequences that alternate the arms (left forearm, right
// forearm, then the upper arms; docs/dressing.md, "Alternating arms") to the profile's. A profile
// whose `assistance` is hold_out or either also gets the sequences in which the person puts a
// forearm through a sleeve the robot holds out (docs/dressing.md, "Hold the sleeve out"); the
// held sleeve's map is then loaded (or labelled) with the others.
// --personalize first labels the profile's own three sleeve maps with cloth trials near the
// failures into DIR/maps/ (a file already there for the same profile, sample and garment is
// reused; docs/dressing.md, "Sleeve maps in minutes") and plans with them. Prints a short
// summary. Exit codes: 0 a plan, 2 bad input (an --out that cannot be written is found before
// planning), 3 no feasible plan (the reason is printed).
//
// Built with toorad::mpi (TOORAD_WITH_MPI), it also runs under `mpirun -np K`: every rank plans,
// the mid level's population slots split over the ranks (each on its --threads) and their
// evaluations shared, so every rank has the same plan; rank 0 checks --out, prints and writes
// (docs/cluster.md). The plan is the single process's, bit for bit, for any K.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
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
#include <toorad/io/garment_json.hpp>
#include <toorad/io/personal_sleeve_maps.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/io/sleeve_maps.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_plan.hpp>
#ifdef TOORAD_PLAN_WITH_URDF
#include <toorad/urdf/robot_file.hpp>
#endif
#ifdef TOORAD_PLAN_WITH_MPI
#include <optional>

#include <toorad/mpi/mpi_process_group.hpp>
#include <toorad/mpi/mpi_session.hpp>
#endif

#include "cli.hpp"

#ifndef TOORAD_FEASIBILITY_DATA_DIR
#define TOORAD_FEASIBILITY_DATA_DIR "examples/data/feasibility"
#endif

namespace {

using toorad_examples::write_file;

struct Arguments {
  std::string profile;
  std::string robot;
  std::string garment;
  std::string dress;       ///< "left", "right" or "" (the profile's arms)
  bool alternate = false;  ///< add the sequences that alternate the arms
  std::string budget = "fast";
  int threads = 0;
  std::uint64_t seed = 1234;
  std::string out = ".";
  std::string maps = TOORAD_FEASIBILITY_DATA_DIR;
  bool maps_given = false;  ///< --maps was given
  bool use_maps = true;
  /// Label the profile's maps into out/maps first, and plan with them.
  bool personalize = false;
  std::array<bool, 3> views = {true, true, true};  ///< front, side, top
  bool help = false;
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
    } else if (arg == "--robot") {
      a.robot = next();
    } else if (arg == "--garment") {
      a.garment = next();
    } else if (arg == "--dress") {
      a.dress = next();
      if (!toorad::parse_side(a.dress))
        throw toorad::InvalidArgument("--dress '" + a.dress + "': must be left or right");
    } else if (arg == "--alternate") {
      a.alternate = true;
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
      a.maps_given = true;
    } else if (arg == "--no-maps") {
      a.use_maps = false;
    } else if (arg == "--personalize") {
      a.personalize = true;
    } else if (arg == "--views") {
      a.views = parse_views(next());
    } else if (arg == "--help" || arg == "-h") {
      a.help = true;
      return a;
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.maps_given && !a.use_maps) throw toorad::InvalidArgument("--maps: not with --no-maps");
  if (a.personalize && (a.maps_given || !a.use_maps))
    throw toorad::InvalidArgument(std::string(a.maps_given ? "--maps" : "--no-maps") +
                                  ": not with --personalize (it plans with the maps it labels)");
  return a;
}

/// --dress SIDE: the robot dresses that arm only, in the subtasks the profile's sequences give it.
void dress_one_arm(const std::string& dress, toorad::PlannerProblem& problem) {
  if (dress.empty()) return;
  const toorad::Side side = *toorad::parse_side(dress);
  if (std::find(problem.dress.begin(), problem.dress.end(), side) == problem.dress.end())
    throw toorad::InvalidArgument("--dress " + dress + ": the profile does not have the robot dress that arm");
  std::vector<std::vector<toorad::Subtask>> sequences;
  for (const std::vector<toorad::Subtask>& sequence : problem.sequences) {
    std::vector<toorad::Subtask> kept;
    for (const toorad::Subtask& t : sequence)
      if (t.side == side) kept.push_back(t);
    if (!kept.empty() && std::find(sequences.begin(), sequences.end(), kept) == sequences.end())
      sequences.push_back(kept);
  }
  problem.dress = {side};
  problem.sequences = sequences;
}

/// --alternate: the sequences that alternate the arms, after the profile's (those it lists already
/// stay where they are), for the profile's assistance (held forearms too, when it holds out).
void add_alternating_sequences(toorad::PlannerProblem& problem, toorad::AssistanceChoice assistance) {
  if (problem.dress.size() != 2)
    throw toorad::InvalidArgument("--alternate: alternates two arms, and the robot dresses one here");
  for (const std::vector<toorad::Subtask>& sequence :
       toorad::assisted_sequences(toorad::alternating_subtask_sequences(problem.dress), assistance))
    if (std::find(problem.sequences.begin(), problem.sequences.end(), sequence) == problem.sequences.end())
      problem.sequences.push_back(sequence);
}

/// The robot of --robot (none: the built-in PR2), set into the problem; what plan.json records.
toorad::PlanRobot load_robot(const std::string& path, toorad::PlannerProblem& problem) {
  toorad::PlanRobot robot;
  if (path.empty()) return robot;
#ifdef TOORAD_PLAN_WITH_URDF
  const toorad::RobotDescription d = toorad::load_robot_file(path);
  problem.chain_robot = std::make_shared<const toorad::ChainRobot>(toorad::chain_robot(d));
  robot.name = d.name;
  robot.file_hash = d.file_hash;
  robot.mount = d.mount;
  robot.joints.clear();
  for (int j = problem.chain_robot->first_arm_joint(); j < d.chain.size(); ++j)
    robot.joints.push_back(d.chain.description(j).name);
  return robot;
#else
  (void)problem;
  throw toorad::InvalidArgument("--robot " + path + ": this build has no URDF support (toorad::urdf)");
#endif
}

/// The garment of --garment (none: the built-in gown), its checks (tool height and stretch limits,
/// garment_checks) set into the problem and,
/// unless --maps was given, its maps folder into args.maps; what plan.json records.
toorad::PlanGarment load_garment(Arguments& args, toorad::PlannerProblem& problem, toorad::Garment& garment) {
  toorad::PlanGarment recorded;
  if (!args.garment.empty()) {
    const toorad::GarmentFile file = toorad::load_garment_file(args.garment);
    garment = file.garment;
    recorded = {garment.name, file.file_hash};
    if (!args.maps_given && args.use_maps && !args.personalize) {
      if (file.sleeve_maps.empty())
        throw toorad::InvalidArgument("--garment " + args.garment +
                                      ": names no sleeve_maps folder; pass --maps DIR, --personalize or --no-maps");
      args.maps = file.sleeve_maps;
    }
  }
  problem.checks = toorad::garment_checks(garment, problem.checks);
  return recorded;
}

/// The processes that plan together: this one alone, or the ranks of an MPI job.
struct Ranks {
  const toorad::ProcessGroup* group = nullptr;  ///< null: this process alone
  bool root = true;                             ///< the one that checks --out, prints and writes
  std::function<int(int)> agree;                ///< rank 0's value, on every rank
};

int run(int argc, char** argv, const Ranks& ranks) {
  Arguments args;
  int status = 0;
  toorad::Profile profile;
  toorad::PlannerProblem problem;
  toorad::PlanRobot robot;
  toorad::Garment garment;
  toorad::PlanGarment plan_garment;
  try {
    args = parse(argc, argv);
    if (args.help) {
      if (ranks.root)
        std::printf(
            "usage: toorad_plan [--profile P.json] [--robot R.json] [--garment G.json] [--dress left|right] "
            "[--alternate]\n"
            "                   [--budget paper|fast] [--threads N] [--seed S] [--out DIR]\n"
            "                   [--maps DIR | --no-maps | --personalize] [--views front,side,top]\n");
      return 0;
    }
    profile = args.profile.empty() ? toorad::default_profile() : toorad::load_profile(args.profile);
    problem = toorad::planner_problem(profile);
    robot = load_robot(args.robot, problem);
    plan_garment = load_garment(args, problem, garment);
    dress_one_arm(args.dress, problem);
    if (args.alternate) add_alternating_sequences(problem, profile.assistance);
    if (args.use_maps && !args.personalize) {
      const toorad::SleeveMapsResult loaded = toorad::load_sleeve_maps(args.maps, profile, garment);
      if (ranks.root)
        for (const std::string& note : loaded.notes) std::fprintf(stderr, "toorad_plan: note: %s\n", note.c_str());
      problem.sleeve_maps = loaded.maps;
    }
    // The folder takes the new files, overwrites no input, and keeps no picture of an old plan.
    if (ranks.root)
      toorad_examples::prepare_output_dir("--out", args.out, {"plan.json", "plan.svg"}, "plan", ".svg",
                                          {args.profile, args.robot, args.garment});
  } catch (const std::exception& e) {
    if (ranks.root) std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    status = 2;
  }
  // Every rank read the same input; only rank 0 prepared --out: its verdict is every rank's.
  status = ranks.agree(status);
  if (status != 0) return status;
  toorad::PlannerOptions budget =
      args.budget == "paper" ? toorad::PlannerOptions::paper() : toorad::PlannerOptions::fast();
  budget.arm_seed = args.seed;

  toorad::ThreadPool pool(args.threads);
  const int processes = ranks.group ? ranks.group->size() : 1;
  if (ranks.root)
    std::fprintf(stderr, "toorad_plan: %s, robot %s, garment %s, budget %s, %zu candidate sequences, %d threads%s\n",
                 toorad::detail::printable(profile.name).c_str(), toorad::detail::printable(robot.name).c_str(),
                 toorad::detail::printable(garment.name).c_str(), budget.name.c_str(), problem.sequences.size(),
                 pool.size(), processes > 1 ? (" on each of " + std::to_string(processes) + " ranks").c_str() : "");
  if (args.personalize) {
    const auto personalize_start = std::chrono::steady_clock::now();
    try {
      toorad::PersonalMapOptions map_options;
      map_options.garment = garment;
      const toorad::PersonalMapsResult personal = toorad::personalize_sleeve_maps(
          profile, args.out + "/maps", map_options, &pool, ranks.group,
          ranks.root ? toorad::ProgressCallback(toorad_examples::print_progress) : toorad::ProgressCallback());
      problem.sleeve_maps = personal.maps.maps;
      if (ranks.root) {
        std::fprintf(stderr, "\n");
        for (const std::string& file : personal.reused) std::fprintf(stderr, "toorad_plan: reused %s\n", file.c_str());
        for (const std::string& file : personal.labelled)
          std::fprintf(stderr, "toorad_plan: labelled %s\n", file.c_str());
        std::fprintf(stderr, "toorad_plan: sleeve maps of %s: %d cloth trials, %.1f s\n",
                     toorad::detail::printable(profile.name).c_str(), personal.trials,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - personalize_start).count());
      }
    } catch (const toorad::InvalidArgument& e) {
      if (ranks.root) std::fprintf(stderr, "toorad_plan: %s\n", e.what());
      return 2;
    } catch (const std::exception& e) {
      if (ranks.root) std::fprintf(stderr, "toorad_plan: %s\n", e.what());
      return 1;
    }
  }
  toorad::Plan plan;
  try {
    plan = toorad::plan_dressing(
        problem, budget, &pool,
        ranks.root ? toorad::ProgressCallback(toorad_examples::print_progress) : toorad::ProgressCallback(),
        ranks.group);
  } catch (const toorad::InvalidArgument& e) {  // a problem the profile poses (a grid too large)
    if (ranks.root) std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    return 2;
  }
  if (!ranks.root) return plan.feasible() ? 0 : 3;

  try {
    const toorad::PlanFileInfo info{
        profile.name, toorad::profile_hash(profile), robot, plan_garment, problem.dress, profile.assistance};
    write_file(args.out + "/plan.json", toorad::write_plan(plan, info).dump(2) + "\n");
    if (plan.feasible()) {
      toorad::SvgOptions svg;
      svg.views = args.views;
      write_file(args.out + "/plan.svg", toorad::render_svg(toorad::plan_scene(problem, plan), svg));
      for (int index : plan.sequences[static_cast<std::size_t>(plan.best)].plans) {
        const toorad::SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
        write_file(args.out + "/plan_" + toorad::to_string(s.subtask) + ".svg",
                   toorad::render_svg(toorad::subtask_plan_scene(problem, s), svg));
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
    const toorad::RobotBasePose<double>& c = s.refined.config;
    const std::string name = toorad::detail::printable(robot.name);
    char where[160];
    if (!problem.chain_robot)
      std::snprintf(where, sizeof where, "PR2 at (%.2f, %.2f) m, %.0f deg, spine %.3f m", c[0], c[1], c[2] * kDeg,
                    c[3]);
    else if (problem.chain_robot->mount().type == toorad::RobotMount::Fixed)
      std::snprintf(where, sizeof where, "%s on its mount", name.c_str());
    else if (problem.chain_robot->lift_joint() >= 0)
      std::snprintf(where, sizeof where, "%s at (%.2f, %.2f) m, %.0f deg, lift %.3f m", name.c_str(), c[0], c[1],
                    c[2] * kDeg, c[3]);
    else std::snprintf(where, sizeof where, "%s at (%.2f, %.2f) m, %.0f deg", name.c_str(), c[0], c[1], c[2] * kDeg);
    std::printf(
        "  %-15s arm (%.1f, %.1f, %.1f, %.1f) deg; %s; R_reach %.2f, R_manip %.3f, F %.3f; %.1f + %.1f + %.1f s\n",
        toorad::to_string(s.subtask).c_str(), s.best.a[0] * kDeg, s.best.a[1] * kDeg, s.best.a[2] * kDeg,
        s.best.a[3] * kDeg, where, s.refined.score.reach, s.refined.score.manipulability, s.objective, s.seconds_grid,
        s.seconds_optimize, s.seconds_refine);
  }
  std::printf("planned in %.1f s; wrote %s/plan.json, plan.svg\n", plan.seconds, args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef TOORAD_PLAN_WITH_MPI
  std::optional<toorad::MpiSession> mpi;
  try {
    mpi.emplace(&argc, &argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toorad_plan: %s\n", e.what());
    return 1;
  }
  const toorad::MpiProcessGroup group(*mpi);
  const Ranks ranks{&group, mpi->root(), [&](int value) {
                      mpi->broadcast(value);
                      return value;
                    }};
#else
  const Ranks ranks{nullptr, true, [](int value) { return value; }};
#endif
  return run(argc, argv, ranks);
}
