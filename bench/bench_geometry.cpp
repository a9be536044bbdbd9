// Capsule queries: toorad's closed forms next to fcl::distance on the same 1024 random pairs
// (r ∈ [0.02, 0.15] m, axis length up to ~0.5 m, poses in a 1 m cube).
//
//   build/release/bench/bench_geometry --benchmark_min_time=0.5
//
// FCL objects and transforms are built once; only the query is timed (result cleared per query,
// default request = FCL's closed form, not the signed GJK/EPA path).
#include <benchmark/benchmark.h>

#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/distance.h>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/geometry/axis_frame.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/convex_distance.hpp>

namespace {

using V3 = toorad::Vec<double, 3>;
using Capsule = toorad::TaperedCapsule<double>;
constexpr std::size_t kPairs = 1024;

std::vector<Capsule> make_capsules(bool tapered) {
  toorad::Rng rng(42);
  std::vector<Capsule> caps(2 * kPairs);
  for (Capsule& c : caps) {
    c.p0 = V3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    c.p1 = c.p0 + V3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    c.r0 = rng.uniform(0.02, 0.15);
    c.r1 = tapered ? rng.uniform(0.01, 0.15) : c.r0;
  }
  return caps;
}

void BM_ToorradCapsuleDistance(benchmark::State& state) {
  const auto caps = make_capsules(state.range(0) != 0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::capsule_capsule_distance(caps[2 * i], caps[2 * i + 1]));
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FclCapsuleDistance(benchmark::State& state) {
  const auto caps = make_capsules(false);
  std::vector<fcl::Capsuled> shapes;
  std::vector<fcl::Transform3d> poses;
  shapes.reserve(caps.size());
  for (const Capsule& c : caps) {
    const V3 axis = c.p1 - c.p0;
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.translation() = 0.5 * (c.p0 + c.p1);
    X.linear() = toorad::rotation_z_to(axis);
    shapes.emplace_back(c.r0, axis.norm());
    poses.push_back(X);
  }
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  std::size_t i = 0;
  for (auto _ : state) {
    result.clear();
    benchmark::DoNotOptimize(
        fcl::distance(&shapes[2 * i], poses[2 * i], &shapes[2 * i + 1], poses[2 * i + 1], request, result));
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ToorradCapsulesWithin(benchmark::State& state) {
  const auto caps = make_capsules(true);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::capsules_within(caps[2 * i], caps[2 * i + 1], 0.0));
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ToorradPointSignedDistance(benchmark::State& state) {
  const auto caps = make_capsules(true);
  std::size_t i = 0;
  V3 gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::capsule_signed_distance(caps[2 * i], caps[2 * i + 1].p0, &gradient));
    benchmark::DoNotOptimize(gradient);
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

std::vector<toorad::OrientedBox<double>> make_boxes() {
  toorad::Rng rng(43);
  std::vector<toorad::OrientedBox<double>> boxes(2 * kPairs);
  for (auto& b : boxes) {
    b.X_WB.linear() =
        Eigen::AngleAxisd(rng.uniform(0, toorad::kPi), V3(rng.normal(), rng.normal(), rng.normal()).normalized())
            .toRotationMatrix();
    b.X_WB.translation() = V3(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));
    b.half_size = V3(rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2));
  }
  return boxes;
}

void BM_ToorradBoxBoxGjk(benchmark::State& state) {
  const auto boxes = make_boxes();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::convex_distance(boxes[2 * i], boxes[2 * i + 1]).distance);
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FclBoxBox(benchmark::State& state) {
  const auto boxes = make_boxes();
  std::vector<fcl::Boxd> shapes;
  for (const auto& b : boxes) shapes.emplace_back(2 * b.half_size);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-9;
  fcl::DistanceResultd result;
  std::size_t i = 0;
  for (auto _ : state) {
    result.clear();
    benchmark::DoNotOptimize(fcl::distance(&shapes[2 * i], fcl::Transform3d(boxes[2 * i].X_WB), &shapes[2 * i + 1],
                                           fcl::Transform3d(boxes[2 * i + 1].X_WB), request, result));
    i = (i + 1) % kPairs;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_ToorradCapsuleDistance)->Arg(0)->Name("capsule_distance/toorad/equal_radii");
BENCHMARK(BM_FclCapsuleDistance)->Name("capsule_distance/fcl/equal_radii");
BENCHMARK(BM_ToorradCapsuleDistance)->Arg(1)->Name("capsule_distance/toorad/tapered");
BENCHMARK(BM_ToorradCapsulesWithin)->Name("capsules_within/toorad/tapered");
BENCHMARK(BM_ToorradPointSignedDistance)->Name("point_signed_distance/toorad/tapered");
BENCHMARK(BM_ToorradBoxBoxGjk)->Name("box_box_distance/toorad/gjk");
BENCHMARK(BM_FclBoxBox)->Name("box_box_distance/fcl/libccd_tol_1e-9");
