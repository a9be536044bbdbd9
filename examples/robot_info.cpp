// Reads a serial chain from a URDF file and prints its movable joints; optionally the tool pose at
// a configuration, and a round trip of random configurations through FK and the IK.
//
//   robot_info --urdf FILE --base LINK --tip LINK [--limits hard|soft] [--q v1,v2,...]
//              [--ik-check N [--seed S]]
//   robot_info --robot ROBOT.json [--limits hard|soft] [--q ...] [--ik-check N [--seed S]] [--svg OUT]
//
// Prints one line per movable joint, "joint NAME TYPE LOWER UPPER" (revolute, continuous or
// prismatic; radians or metres; a continuous joint's limits print as -inf inf); with --q a line
// "pose" and the 12 entries of the top three rows of X_base_tip, row-major, 17 significant digits;
// with --ik-check N, N random configurations within the limits (seed S, default 1) go through FK
// and back through the IK (solve_chain_ik_near from the middle of the limits), and one line says
// how many were solved (an IK solution whose FK meets the pose within 1e-6 m and 1e-6 rad), the
// largest errors of the solved ones and the mean time of an IK call. Joints before the arm's last 7
// (a lift) are held at the sampled values. docs/robots.md has the rules. Exit code 0, or 2 on a bad
// argument or file (message on stderr). With --robot the chain, limit set and collision geometry
// come from a robot file (docs/robots.md#robot-files), and --svg draws the robot's collision
// geometry at --q (default: the middle of the limits) beside the built-in person in the wheelchair:
// on its mount, or, for a mobile robot or a stand, at x 0.9 m, y -0.7 m facing the person.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/core/check.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/chain_ik.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/urdf/robot_file.hpp>
#include <toorad/urdf/urdf_chain.hpp>
#include <toorad/viz/svg.hpp>
#include <toorad/viz/svg_person.hpp>
#include <toorad/viz/svg_robot.hpp>

#include "cli.hpp"

namespace {

struct Arguments {
  std::string urdf, base, tip, robot, svg;
  toorad::JointLimitSet limits = toorad::JointLimitSet::Hard;
  bool has_limits = false;
  std::vector<double> q;
  bool has_q = false;
  long long ik_check = 0;
  long long seed = 1;
  bool has_seed = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    toorad_examples::refuse_repeat(seen, arg);
    if (arg == "--urdf") {
      a.urdf = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--base") {
      a.base = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--tip") {
      a.tip = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--limits") {
      const std::string v = toorad_examples::option_value(argc, argv, i);
      if (v != "hard" && v != "soft") throw toorad::InvalidArgument("--limits '" + v + "': must be hard or soft");
      a.limits = v == "soft" ? toorad::JointLimitSet::Soft : toorad::JointLimitSet::Hard;
      a.has_limits = true;
    } else if (arg == "--robot") {
      a.robot = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--svg") {
      a.svg = toorad_examples::option_value(argc, argv, i);
    } else if (arg == "--q") {
      a.q = toorad_examples::parse_number_list("--q", toorad_examples::option_value(argc, argv, i));
      a.has_q = true;
    } else if (arg == "--ik-check") {
      a.ik_check =
          toorad_examples::parse_integer("--ik-check", toorad_examples::option_value(argc, argv, i), 1, 1000000);
    } else if (arg == "--seed") {
      a.seed = toorad_examples::parse_integer("--seed", toorad_examples::option_value(argc, argv, i), 0, (1LL << 53));
      a.has_seed = true;
    } else {
      throw toorad::InvalidArgument("unknown argument '" + arg + "' (see the comment at the top of robot_info.cpp)");
    }
  }
  if (!a.robot.empty()) {
    if (!a.urdf.empty() || !a.base.empty() || !a.tip.empty())
      throw toorad::InvalidArgument("--robot: not with --urdf, --base or --tip (the robot file names them)");
  } else {
    if (a.urdf.empty()) throw toorad::InvalidArgument("--urdf: missing (or give --robot)");
    if (a.base.empty()) throw toorad::InvalidArgument("--base: missing");
    if (a.tip.empty()) throw toorad::InvalidArgument("--tip: missing");
    if (!a.svg.empty()) throw toorad::InvalidArgument("--svg: draws a robot file's geometry; give --robot");
  }
  if (!a.svg.empty()) toorad_examples::check_output_file("--svg", a.svg, {a.robot});
  if (a.has_seed && a.ik_check == 0) throw toorad::InvalidArgument("--seed: only with --ik-check");
  return a;
}

const char* joint_type(const toorad::RobotChain<double>& chain, int i) {
  if (chain.description(i).continuous) return "continuous";
  return chain.joint(i).type == toorad::JointType::Prismatic ? "prismatic" : "revolute";
}

/// Rotation angle between two orientations [rad].
double rotation_error(const toorad::Iso3<double>& a, const toorad::Iso3<double>& b) {
  return Eigen::AngleAxisd(toorad::Mat<double, 3, 3>(a.linear().transpose() * b.linear())).angle();
}

void ik_check(const toorad::RobotChain<double>& chain, const toorad::ChainLimits<double>& limits, long long count,
              long long seed) {
  const toorad::ChainIk ik(chain, limits);
  toorad::ChainIkData data(ik);
  toorad::Rng rng(static_cast<std::uint64_t>(seed), 0x696b);  // "ik"
  long long solved = 0;
  double max_position = 0, max_rotation = 0, seconds = 0;
  toorad::ChainConfig<double> q_ref = limits.middle();
  for (long long n = 0; n < count; ++n) {
    const toorad::ChainConfig<double> q = limits.sample(rng);
    // The reference holds the lift (if any) and starts the search at the middle of the limits.
    for (int i = 0; i < ik.held_joints(); ++i) q_ref[i] = q[i];
    const toorad::Iso3<double> X = toorad::tip_pose(chain, q);
    const auto start = std::chrono::steady_clock::now();
    toorad::solve_chain_ik_near(ik, data, X, q_ref);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double best_position = std::numeric_limits<double>::infinity(), best_rotation = best_position;
    for (int s = 0; s < data.size(); ++s) {
      const toorad::Iso3<double> Y = toorad::tip_pose(chain, data[s]);
      const double p = (Y.translation() - X.translation()).norm(), r = rotation_error(X, Y);
      if (std::max(p, r) < std::max(best_position, best_rotation)) best_position = p, best_rotation = r;
    }
    if (best_position <= 1e-6 && best_rotation <= 1e-6) {
      ++solved;
      max_position = std::max(max_position, best_position);
      max_rotation = std::max(max_rotation, best_rotation);
    }
  }
  std::printf("ik_check solved %lld of %lld max_position_error_m %.3g max_rotation_error_rad %.3g mean_us %.2f\n",
              solved, count, max_position, max_rotation, 1e6 * seconds / static_cast<double>(count));
}

/// The robot's collision geometry at q beside the built-in person in the wheelchair.
void write_picture(const toorad::RobotDescription& robot, const toorad::ChainConfig<double>& q,
                   const std::string& out) {
  const toorad::RobotCollisionModel model = toorad::robot_collision_model(robot);
  toorad::RobotCollisionData data(model);
  toorad::RobotChainData<double> frames(robot.chain);
  toorad::forward_kinematics(robot.chain, frames, q);
  const toorad::Iso3<double> X_WB =
      robot.mount.base_pose(toorad::RobotBasePose<double>(0.9, -0.7, 0.75 * toorad::kPi, 0));
  toorad::pose_robot_collision(model, data, frames, X_WB);
  toorad::SvgScene scene("toorad robot: " + robot.name + " (" + toorad::to_string(robot.mount.type) + ")");
  scene.add_note(std::to_string(model.size()) + " collision shapes from " +
                 (robot.urdf_collision ? "the URDF" : "the robot file") + "; " +
                 (toorad::robot_self_collision(model, data).first >= 0 ? "in self-collision" : "no self-collision"));
  toorad::add_wheelchair(scene, toorad::Wheelchair<double>());
  const toorad::HumanModel<double> person;
  toorad::add_person(scene, person, toorad::ArmAngles<double>(), toorad::ArmAngles<double>());
  toorad::add_robot_shapes(scene, model, data, "robot_", robot.name);
  toorad_examples::write_file(out, toorad::render_svg(scene));
  std::printf("wrote %s\n", out.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments a = parse(argc, argv);
    std::optional<toorad::RobotDescription> robot;
    if (!a.robot.empty()) robot = toorad::load_robot_file(a.robot);
    const toorad::RobotChain<double> chain = robot ? robot->chain : toorad::load_urdf_chain(a.urdf, a.base, a.tip);
    const toorad::ChainLimits<double> limits = chain.limits(robot && !a.has_limits ? robot->limit_set : a.limits);
    for (int i = 0; i < chain.size(); ++i)
      std::printf("joint %s %s %.17g %.17g\n", chain.description(i).name.c_str(), joint_type(chain, i), limits.lower[i],
                  limits.upper[i]);
    toorad::ChainConfig<double> q = limits.middle();
    if (a.has_q) {
      if (static_cast<int>(a.q.size()) != chain.size())
        throw toorad::InvalidArgument("--q: " + std::to_string(a.q.size()) + " values for " +
                                      std::to_string(chain.size()) + " movable joints");
      for (int i = 0; i < chain.size(); ++i) {
        q[i] = a.q[static_cast<std::size_t>(i)];
        if (!(q[i] >= limits.lower[i] && q[i] <= limits.upper[i]))
          throw toorad::InvalidArgument("--q: value " + std::to_string(i + 1) + " (" + chain.description(i).name +
                                        ") = " + std::to_string(q[i]) + " is outside its limits [" +
                                        std::to_string(limits.lower[i]) + ", " + std::to_string(limits.upper[i]) + "]");
      }
      const toorad::Iso3<double> X = toorad::tip_pose(chain, q);
      std::printf("pose");
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) std::printf(" %.17g", X.matrix()(r, c));
      std::printf("\n");
    }
    if (a.ik_check > 0) ik_check(chain, limits, a.ik_check, a.seed);
    if (!a.svg.empty()) write_picture(*robot, q, a.svg);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_info: %s\n", e.what());
    return 2;
  }
}
