// IK of URDF arms side by side with KDL: toorad's solve_chain_ik_near and KDL's
// ChainIkSolverPos_LMA on the same poses (FK of random in-limit configurations) from the same
// starts (the middle of the limits, then ChainIk's 32 random starts in turn until one meets the
// pose within 1e-6 m and 1e-6 rad inside the limits; KDL ignores limits, so its answers are
// checked). Also the forward kinematics of each chain, and the all-solutions sweep.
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

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/robot/chain_ik.hpp>
#include <toorad/robot/robot_chain.hpp>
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
        middle(chain.size()) {
    for (int i = 0; i < chain.size(); ++i)
      middle[i] = std::isfinite(limits.lower[i]) ? 0.5 * (limits.lower[i] + limits.upper[i]) : 0.0;
    toorad::Rng rng(7);
    for (int n = 0; n < 1000; ++n) {
      toorad::ChainConfig<double> q(chain.size());
      for (int i = 0; i < chain.size(); ++i)
        q[i] = std::isfinite(limits.lower[i]) ? rng.uniform(limits.lower[i], limits.upper[i])
                                              : rng.uniform(-toorad::kPi, toorad::kPi);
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
  const KDL::Chain kdl = toorad::test::kdl_chain(kRobots + kArms[state.range(0)].file, kArms[state.range(0)].base,
                                                 kArms[state.range(0)].tool);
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
  const KDL::Chain kdl = toorad::test::kdl_chain(kRobots + kArms[state.range(0)].file, kArms[state.range(0)].base,
                                                 kArms[state.range(0)].tool);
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

}  // namespace
