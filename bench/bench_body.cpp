// The per-configuration cost of the person model, as the 2.5° grid search pays it: arm forward
// kinematics + self-collision + wheelchair collision + range of motion (with predicates) + torque.
//
//   build/release/bench/bench_body --benchmark_min_time=0.5
//
#include <benchmark/benchmark.h>

#include <vector>

#include <toorad/body.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>

namespace {

using A = toorad::ArmAngles<double>;

std::vector<A> grid_sample() {
  const toorad::RangeOfMotion<double> rom;
  toorad::Rng rng(3);
  std::vector<A> configs(1024);
  for (A& a : configs)
    for (int i = 0; i < 4; ++i) a[i] = rng.uniform(rom.lower[i], rom.upper[i]);
  return configs;
}

std::vector<toorad::ArmPose<double>> grid_poses(const toorad::HumanModel<double>& model) {
  const auto configs = grid_sample();
  std::vector<toorad::ArmPose<double>> poses(configs.size());
  for (std::size_t k = 0; k < configs.size(); ++k)
    toorad::arm_forward_kinematics(model, poses[k], toorad::Side::Left, configs[k]);
  return poses;
}

void BM_ArmForwardKinematics(benchmark::State& state) {
  const toorad::HumanModel<double> model;
  const auto configs = grid_sample();
  toorad::ArmPose<double> pose;
  std::size_t i = 0;
  for (auto _ : state) {
    toorad::arm_forward_kinematics(model, pose, toorad::Side::Left, configs[i]);
    benchmark::DoNotOptimize(pose.fist);
    i = (i + 1) % configs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ConfigurationHotPath(benchmark::State& state) {
  const toorad::HumanModel<double> model;
  const toorad::Wheelchair<double> chair;
  toorad::RangeOfMotion<double> rom;
  rom.forearm_elevation_tolerance_rad = 30 * toorad::kPi / 180;
  const auto configs = grid_sample();
  toorad::ArmPose<double> pose;
  std::size_t i = 0, feasible = 0;
  for (auto _ : state) {
    const A& a = configs[i];
    toorad::arm_forward_kinematics(model, pose, toorad::Side::Left, a, toorad::ArmPoseContent::Collision);
    const auto collision = toorad::check_self_collision(model, pose, 0.0, toorad::ContactDetail::FirstContact);
    const auto seat = toorad::check_wheelchair_collision(chair, pose, 0.0, toorad::ContactDetail::FirstContact);
    const auto range = toorad::check_range_of_motion(rom, a, pose);
    const double cost = toorad::torque_cost(model, pose);
    feasible += !collision.colliding && !seat.colliding && range.feasible;
    benchmark::DoNotOptimize(cost);
    i = (i + 1) % configs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["feasible_fraction"] = double(feasible) / double(state.iterations());
}

}  // namespace

BENCHMARK(BM_ArmForwardKinematics)->Name("arm_forward_kinematics");
void BM_WheelchairCheck(benchmark::State& state) {
  const toorad::HumanModel<double> model;
  const toorad::Wheelchair<double> chair;
  const auto poses = grid_poses(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::check_wheelchair_collision(chair, poses[i]).colliding);
    i = (i + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SelfCollision(benchmark::State& state) {
  const toorad::HumanModel<double> model;
  const auto poses = grid_poses(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::check_self_collision(model, poses[i]).colliding);
    i = (i + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SelfCollisionFirstContact(benchmark::State& state) {
  const toorad::HumanModel<double> model;
  const auto poses = grid_poses(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        toorad::check_self_collision(model, poses[i], 0.0, toorad::ContactDetail::FirstContact).colliding);
    i = (i + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_SelfCollision)->Name("self_collision/deepest_overlap");
BENCHMARK(BM_SelfCollisionFirstContact)->Name("self_collision/first_contact");
BENCHMARK(BM_WheelchairCheck)->Name("wheelchair_collision");
BENCHMARK(BM_ConfigurationHotPath)->Name("configuration_hot_path/fk+self+wheelchair+rom+torque");
