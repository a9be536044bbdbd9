// IK of URDF arms side by side with KDL: toorad's solve_chain_ik_near and KDL's
// ChainIkSolverPos_LMA on the same poses (FK of random in-limit configurations) from the same
// starts (the middle of the limits, then ChainIk's 32 random starts in turn until one meets the
// pose within 1e-6 m and 1e-6 rad inside the limits; KDL ignores limits, so its answers are
// checked). Also the forward kinematics of each chain, the all-solutions sweep, and the cost of a
// collision check of each shipped robot file's geometry (FCL) against the seated person and the
// wheelchair, and the robot score (chain_reach_score) of each next to the PR2's built-in one.
//
//   taskset -c 1 build/release/bench/bench_urdf --benchmark_min_time=2
//
// Counters: solved (share of poses answered), per_solution_us (time / poses solved).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

#include <fcl/narrowphase/collision_object.h>

#include <toorad/body/human_model.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/dressing/chain_reach_score.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/geometry/fcl_shapes.hpp>
#include <toorad/robot/chain_ik.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/robot_collision.hpp>
#include <toorad/urdf/robot_file.hpp>
#include <toorad/urdf/urdf_chain.hpp>

#include "support/kdl_from_urdf.hpp"

namespace {

const std::string kRobots = std::string(TOORAD_EXAMPLES_DATA_DIR) + "/robots/";

struct Arm {
  const char* file;
  const char* base;
  const char* tool;
};
const Arm kArms[] = {{"panda/panda.urdf", "panda_link0", "panda_grasptarget"},
                     {"gen3/GEN3_URDF_V12.urdf", "base_link", "EndEffector_Link"}};

/// KDL's chain of an arm, built from the same URDF.
KDL::Chain kdl_of(const Arm& arm) { return toorad::test::kdl_chain(kRobots + arm.file, arm.base, arm.tool); }

struct Problem {
  toorad::RobotChain<double> chain;
  toorad::ChainLimits<double> limits;
  toorad::ChainIk ik;
  toorad::ChainConfig<double> middle;
  std::vector<toorad::Iso3<double>> poses;
  std::vector<toorad::ChainConfig<double>> configs;

  explicit Problem(const Arm& arm)
      : chain(toorad::load_urdf_chain(kRobots + arm.file, arm.base, arm.tool)),
        limits(chain.limits(toorad::JointLimitSet::Hard)),
        ik(chain, limits),
        middle(limits.middle()) {
    toorad::Rng rng(7);
    for (int n = 0; n < 1000; ++n) {
      const toorad::ChainConfig<double> q = limits.sample(rng);
      configs.push_back(q);
      poses.push_back(toorad::tip_pose(chain, q));
    }
  }

  bool meets(const toorad::ChainConfig<double>& q, const toorad::Iso3<double>& X) const {
    if (!limits.contains(q)) return false;
    const toorad::Iso3<double> Y = toorad::tip_pose(chain, q);
    const double rotation = Eigen::AngleAxisd(toorad::Mat<double, 3, 3>(Y.linear().transpose() * X.linear())).angle();
    return (Y.translation() - X.translation()).norm() <= 1e-6 && std::fabs(rotation) <= 1e-6;
  }
};

void report(benchmark::State& state, long solved, long poses) {
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(poses);
  // total time / poses solved
  state.counters["per_solution_us"] =
      benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_TooradIkNear(benchmark::State& state) {
  const Problem p(kArms[state.range(0)]);
  toorad::ChainIkData data(p.ik);
  std::size_t i = 0;
  long solved = 0, poses = 0;
  for (auto _ : state) {
    const int n = toorad::solve_chain_ik_near(p.ik, data, p.poses[i], p.middle);
    solved += n > 0 && p.meets(data[0], p.poses[i]);
    ++poses;
    i = (i + 1) % p.poses.size();
  }
  report(state, solved, poses);
  state.SetLabel(p.chain.name());
}
BENCHMARK(BM_TooradIkNear)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_KdlLma(benchmark::State& state) {
  const Problem p(kArms[state.range(0)]);
  const KDL::Chain kdl = kdl_of(kArms[state.range(0)]);
  const unsigned n = kdl.getNrOfJoints();
  KDL::ChainIkSolverPos_LMA solver(kdl, 1e-11, 500, 1e-15);
  KDL::JntArray start(n), out(n);
  std::size_t i = 0;
  long solved = 0, poses = 0;
  toorad::ChainConfig<double> q(p.chain.size());
  for (auto _ : state) {
    const toorad::Iso3<double>& X = p.poses[i];
    KDL::Frame target;
    for (int r = 0; r < 3; ++r) {
      target.p(r) = X.translation()[r];
      for (int c = 0; c < 3; ++c) target.M(r, c) = X.linear()(r, c);
    }
    bool ok = false;
    for (int s = -1; s < static_cast<int>(p.ik.starts().size()) && !ok; ++s) {
      const toorad::ChainConfig<double>& seed = s < 0 ? p.middle : p.ik.starts()[static_cast<std::size_t>(s)];
      for (unsigned j = 0; j < n; ++j) start(j) = seed[static_cast<int>(j)];
      if (solver.CartToJnt(start, target, out) < 0) continue;
      for (unsigned j = 0; j < n; ++j) {
        const int k = static_cast<int>(j);
        q[k] = p.chain.description(k).continuous ? std::remainder(out(j), 2 * toorad::kPi) : out(j);
      }
      ok = p.meets(q, X);
    }
    solved += ok;
    ++poses;
    i = (i + 1) % p.poses.size();
  }
  report(state, solved, poses);
  state.SetLabel(p.chain.name());
}
BENCHMARK(BM_KdlLma)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_TooradIkAllSolutions(benchmark::State& state) {
  const Problem p(kArms[state.range(0)]);
  toorad::ChainIkData data(p.ik);
  std::size_t i = 0;
  long solutions = 0;
  for (auto _ : state) {
    solutions += toorad::solve_chain_ik(p.ik, data, p.poses[i], p.middle);
    i = (i + 1) % p.poses.size();
  }
  state.counters["solutions"] = benchmark::Counter(static_cast<double>(solutions), benchmark::Counter::kAvgIterations);
  state.SetLabel(p.chain.name());
}
BENCHMARK(BM_TooradIkAllSolutions)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ChainToolPose(benchmark::State& state) {
  const Problem p(kArms[state.range(0)]);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::tip_pose(p.chain, p.configs[i]));
    i = (i + 1) % p.configs.size();
  }
  state.SetLabel(p.chain.name());
}
BENCHMARK(BM_ChainToolPose)->Arg(0)->Arg(1);

void BM_KdlToolPose(benchmark::State& state) {
  const Problem p(kArms[state.range(0)]);
  const KDL::Chain kdl = kdl_of(kArms[state.range(0)]);
  KDL::ChainFkSolverPos_recursive fk(kdl);
  KDL::JntArray q(kdl.getNrOfJoints());
  KDL::Frame X;
  std::size_t i = 0;
  for (auto _ : state) {
    for (unsigned j = 0; j < kdl.getNrOfJoints(); ++j) q(j) = p.configs[i][static_cast<int>(j)];
    fk.JntToCart(q, X);
    benchmark::DoNotOptimize(X);
    i = (i + 1) % p.configs.size();
  }
  state.SetLabel(p.chain.name());
}
BENCHMARK(BM_KdlToolPose)->Arg(0)->Arg(1);

/// The 50th-percentile person at rest and the wheelchair, as toorad's collision world.
toorad::CollisionWorld<double> bench_person_world() {
  toorad::CollisionWorld<double> world;
  const toorad::HumanModel<double> human;
  for (int k = 0; k < toorad::kBodyPartCount; ++k)
    world.add(toorad::CollisionShape<double>::of(human.rest_capsule(static_cast<toorad::BodyPart>(k))),
              toorad::to_string(static_cast<toorad::BodyPart>(k)));
  const toorad::Wheelchair<double> chair;
  for (int i = 0; i < toorad::Wheelchair<double>::kBoxCount; ++i)
    world.add(toorad::CollisionShape<double>::of(chair.box(i)), "wheelchair box " + std::to_string(i));
  for (int i = 0; i < 2; ++i)
    world.add(toorad::CollisionShape<double>::of(chair.wheel(i)), "wheelchair wheel " + std::to_string(i));
  return world;
}

const char* const kRobotFiles[] = {"pr2.json", "panda-mobile.json", "gen3-wheelchair.json"};

/// One collision check of a posed robot: forward kinematics, posing, every obstacle (to the first
/// contact) and the self-collision pairs, at random in-limit configurations; the base beside the
/// person's right arm (mobile robots) or on its mount.
void BM_RobotFileCollision(benchmark::State& state) {
  const toorad::RobotDescription robot = toorad::load_robot_file(kRobots + kRobotFiles[state.range(0)]);
  const toorad::RobotCollisionModel model = toorad::robot_collision_model(robot);
  toorad::RobotCollisionData data(model);
  toorad::RobotChainData<double> frames(robot.chain);
  const std::vector<fcl::CollisionObjectd> obstacles = toorad::fcl_objects(bench_person_world());
  const toorad::Iso3<double> X_WB =
      robot.mount.base_pose(toorad::RobotBasePose<double>(1.0, -0.8, 0.75 * toorad::kPi, 0));
  const toorad::ChainLimits<double> limits = robot.chain.limits(robot.limit_set);
  toorad::Rng rng(3);
  std::vector<toorad::ChainConfig<double>> configs(512);
  for (toorad::ChainConfig<double>& q : configs) q = limits.sample(rng);
  std::size_t i = 0;
  long clear = 0, self_clear = 0, checks = 0;
  for (auto _ : state) {
    toorad::forward_kinematics(robot.chain, frames, configs[i]);
    toorad::pose_robot_collision(model, data, frames, X_WB);
    bool hit = toorad::robot_self_collision(model, data).first >= 0;
    self_clear += !hit;
    for (std::size_t k = 0; k < obstacles.size() && !hit; ++k) hit = toorad::robot_collides(model, data, obstacles[k]);
    clear += !hit;
    ++checks;
    i = (i + 1) % configs.size();
  }
  state.counters["clear"] = static_cast<double>(clear) / static_cast<double>(checks);
  state.counters["self_clear"] = static_cast<double>(self_clear) / static_cast<double>(checks);
  state.counters["shapes"] = model.size();
  state.SetLabel(robot.name);
}
BENCHMARK(BM_RobotFileCollision)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// Eight goals along a smooth PR2 arm motion from a base pose (TOORAD's optimization samples 8),
/// as the PR2 gripper's poses in W; `X_GT` turns them into another robot's tool link poses (the
/// same sleeve-holding frame T).
std::vector<toorad::RobotGoal<double>> score_goals(const toorad::Iso3<double>& X_GT_robot) {
  const toorad::Pr2Model<double> pr2;
  const toorad::RobotBasePose<double> c(0.9, -0.4, 2.6, 0.2);
  toorad::Vec<double, 7> q;
  q << -0.6, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2;
  std::vector<toorad::RobotGoal<double>> goals;
  for (int g = 0; g < 8; ++g) {
    toorad::Vec<double, 7> qg = q;
    qg[0] += 0.05 * g;
    qg[3] += 0.03 * g;
    toorad::RobotGoal<double> goal;
    goal.X_WG = toorad::base_footprint_pose(c) * toorad::pr2_tool_pose(pr2, toorad::pr2_full_config(c[3], qg)) *
                toorad::pr2_grasp_right() * X_GT_robot.inverse();
    goal.check_gown_box = g < 3;
    goals.push_back(goal);
  }
  return goals;
}

/// The built-in PR2 score on the same goals, person and wheelchair (toorad's own geometry).
void BM_Pr2BuiltinScore(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const toorad::RobotBasePose<double> c(0.9, -0.4, 2.6, 0.2);
  const std::vector<toorad::RobotGoal<double>> goals = score_goals(toorad::pr2_grasp_right());
  const toorad::CollisionWorld<double> world = bench_person_world();
  toorad::RobotEnvironment<double> env;
  env.obstacles = &world;
  auto ws = std::make_unique<toorad::RobotReachWorkspace<double>>(8);
  double reach = 0;
  for (auto _ : state) reach = toorad::robot_reach_score(model, goals, c, env, *ws).reach;
  state.counters["reach"] = reach;
}
BENCHMARK(BM_Pr2BuiltinScore)->Unit(benchmark::kMicrosecond);

/// chain_reach_score of each shipped robot file on those goals (the PR2 at the built-in's base
/// pose; the Panda there at its height; the Gen3 on its mount), FCL geometry.
void BM_ChainReachScore(benchmark::State& state) {
  const toorad::RobotDescription d = toorad::load_robot_file(kRobots + kRobotFiles[state.range(0)]);
  const toorad::ChainRobot robot = toorad::chain_robot(d);
  const std::vector<toorad::RobotGoal<double>> goals = score_goals(d.X_GT_right);
  const toorad::CollisionWorld<double> world = bench_person_world();
  const std::vector<fcl::CollisionObjectd> obstacles = toorad::fcl_objects(world);
  const toorad::RobotBasePose<double> c(0.9, -0.4, 2.6, 0.2);
  const toorad::Iso3<double> X_WB = d.mount.base_pose(c);
  const double lift = d.lift_joint >= 0 ? c[3] : 0.0;
  toorad::ChainReachWorkspace ws(robot, 8);
  toorad::RobotReachScore<double> score;
  for (auto _ : state)
    score = toorad::chain_reach_score(robot, goals, X_WB, lift, toorad::ChainRobotEnvironment{&obstacles, &world}, ws);
  state.counters["reach"] = score.reach;
  state.counters["status"] = static_cast<double>(score.status);
  state.SetLabel(d.name);
}
BENCHMARK(BM_ChainReachScore)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
