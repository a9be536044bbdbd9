// The sleeve: its mesh, the outcome signals and rule on constructed cases, and the end-to-end trial
// properties T8 (a)–(d) of docs/validation.md plus determinism. The grid properties (symmetry,
// refinement, Fig. 3) are measured by examples/sleeve_sweep and reported in docs/fidelity.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <toorad/cloth/sleeve.hpp>
#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/cloth/sleeve_trial.hpp>
#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/types.hpp>
#include <toorad/geometry/capsule.hpp>

#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

using V3 = Vec<double, 3>;

/// T8's scene: a horizontal forearm (0.0552 → 0.0528 m, 0.2425 m long) and a fist ball (r 0.05),
/// elbow at the origin, hand towards +x.
SleeveArm<double> t8_arm() {
  const V3 elbow = V3::Zero(), wrist(0.2425, 0, 0), fist(0.2425 + 0.0573, 0, 0);
  return make_sleeve_arm<double>({make_tapered_capsule<double>(elbow, wrist, 0.0552, 0.0528),
                                  make_tapered_capsule<double>(wrist, fist, 0.0528, 0.05)});
}

struct Trial {
  SleeveOptions<double> parameters;
  SleeveMesh<double> sleeve = make_sleeve(parameters);
  ClothModel<double> model{sleeve.mesh, parameters.cloth};
  SleeveTrialResult<double> run(double y, double z, double speed = 0.10, bool stop_when_decided = false) const {
    ClothData<double> data(model);
    SleeveTrialOptions<double> options;
    options.speed = speed;
    options.stop_when_decided = stop_when_decided;
    const auto arm = t8_arm();
    return run_sleeve_trial(model, data, sleeve, arm, straight_pull_path(arm, y, z), options);
  }
};

const Trial& trial() {
  static const Trial t;
  return t;
}

/// A ring of `n` points of radius r around the x axis at x = x0, centre offset by (0, dy, dz).
std::vector<V3> ring(int n, double r, double x0, double dy = 0, double dz = 0) {
  std::vector<V3> p;
  for (int j = 0; j < n; ++j) {
    const double phi = 2 * toorad::kPi * j / n;
    p.emplace_back(x0, dy + r * std::sin(phi), dz + r * std::cos(phi));
  }
  return p;
}

bool encircles(const ArmAxis<double>& axis, const std::vector<V3>& points) {
  std::vector<double> x, y, z;
  std::vector<int> index;
  for (const V3& p : points) {
    index.push_back(static_cast<int>(x.size()));
    x.push_back(p.x());
    y.push_back(p.y());
    z.push_back(p.z());
  }
  return rim_encircles(axis, x.data(), y.data(), z.data(), index);
}

}  // namespace

TEST_CASE("sleeve: the tube has the requested openings and grip", "[cloth][sleeve]") {
  SleeveOptions<double> p;
  const auto sleeve = make_sleeve(p);
  REQUIRE(sleeve.mesh.positions.cols() == p.around * p.rings);
  REQUIRE(sleeve.armhole.size() == static_cast<std::size_t>(p.around));
  auto perimeter = [&](const std::vector<int>& rim) {
    double l = 0;
    for (std::size_t k = 0; k < rim.size(); ++k)
      l += (sleeve.mesh.positions.col(rim[k]) - sleeve.mesh.positions.col(rim[(k + 1) % rim.size()])).norm();
    return l;
  };
  // A polygon inscribed in the circle: perimeter 2πR·sin(π/n)/(π/n).
  const double inscribed = std::sin(toorad::kPi / p.around) / (toorad::kPi / p.around);
  CHECK(perimeter(sleeve.armhole) == Approx(p.armhole_perimeter * inscribed).epsilon(1e-12));
  CHECK(perimeter(sleeve.cuff) == Approx(p.cuff_perimeter * inscribed).epsilon(1e-12));
  CHECK(sleeve.mesh.positions.row(0).minCoeff() == Approx(-p.length));
  // Gripped: armhole particles within half the jaw (arc) of the top, the top at the tool origin.
  const double radius = p.armhole_perimeter / (2 * toorad::kPi);
  for (int i : sleeve.mesh.gripped) {
    const V3 q = sleeve.mesh.positions.col(i);
    CHECK(i < p.around);
    CHECK(radius * std::acos(1 + q.z() / radius) <= p.jaw_width / 2 + 1e-12);
  }
  CHECK(sleeve.mesh.gripped.size() == 10);  // arc 0.16 m at a 0.0152 m spacing: 5 on each side of the top
  // The two particles beside the top, half a step from it on either side of the plane y = 0.
  const double half_step = toorad::kPi / p.around;
  CHECK(
      (sleeve.mesh.positions.col(0) - V3(0, radius * std::sin(half_step), radius * (std::cos(half_step) - 1))).norm() <
      1e-15);
  // Exact mirror symmetry about y = 0, declared: particle (k, j) ↔ (k, around − 1 − j).
  REQUIRE(sleeve.mesh.mirror.size() == static_cast<std::size_t>(p.around * p.rings));
  for (int k = 0; k < p.rings; ++k) {
    for (int j = 0; j < p.around; ++j) {
      const int i = k * p.around + j, image = k * p.around + p.around - 1 - j;
      CHECK(sleeve.mesh.mirror[static_cast<std::size_t>(i)] == image);
      const V3 a = sleeve.mesh.positions.col(i), b = sleeve.mesh.positions.col(image);
      CHECK((a.x() == b.x() && a.y() == -b.y() && a.z() == b.z()));
      CHECK(a.y() != 0);
      CHECK(sleeve.mesh.particle_masses[static_cast<std::size_t>(i)] ==
            sleeve.mesh.particle_masses[static_cast<std::size_t>(image)]);
    }
  }
  double mass = 0;
  for (double m : sleeve.mesh.particle_masses) mass += m;
  CHECK(mass == Approx(p.mass).epsilon(1e-12));
  // The model accepts the declared symmetry (it checks edges, triangles, masses and the grip).
  CHECK(ClothModel<double>(sleeve.mesh, p.cloth).mirror() == sleeve.mesh.mirror);
}

TEST_CASE("sleeve: bad parameters are named", "[cloth][sleeve][validation]") {
  using test::invalid_argument_message;
  auto message = [](auto&& edit) {
    SleeveOptions<double> p;
    edit(p);
    return invalid_argument_message([&] { make_sleeve(p); });
  };
  auto contains = [](const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; };
  CHECK(contains(message([](auto& p) { p.around = 7; }), "SleeveOptions.around = 7"));
  CHECK(contains(message([](auto& p) { p.rings = 1; }), "SleeveOptions.rings = 1"));
  CHECK(contains(message([](auto& p) { p.length = -0.4; }), "SleeveOptions.length = -0.4"));
  CHECK(contains(message([](auto& p) { p.cuff_perimeter = std::numeric_limits<double>::quiet_NaN(); }),
                 "SleeveOptions.cuff_perimeter = nan"));
  CHECK(contains(message([](auto& p) { p.jaw_width = 0; }), "SleeveOptions.jaw_width = 0"));
  CHECK(contains(invalid_argument_message([] { make_sleeve_arm<double>({}); }), "0 limbs: needs 1 to 8"));
  CHECK(contains(invalid_argument_message([] {
                   make_sleeve_arm<double>({make_tapered_capsule<double>(V3::Zero(), V3(0.2, 0, 0), 0.05, 0.05),
                                            make_tapered_capsule<double>(V3(0.3, 0, 0), V3(0.4, 0, 0), 0.05, 0.05)});
                 }),
                 "limbs 0 and 1 are not joined"));
  const auto arm = t8_arm();
  CHECK(contains(invalid_argument_message([&] {
                   ClothData<double> data(trial().model);
                   SleeveTrialOptions<double> options;
                   options.speed = 0;
                   run_sleeve_trial(trial().model, data, trial().sleeve, arm, straight_pull_path(arm, 0.0, 0.1),
                                    options);
                 }),
                 "SleeveTrialOptions.speed = 0"));
  CHECK(contains(invalid_argument_message([&] {
                   ClothData<double> data(trial().model);
                   SleeveTrialOptions<double> options;
                   options.rule.stall_distance = std::numeric_limits<double>::quiet_NaN();
                   run_sleeve_trial(trial().model, data, trial().sleeve, arm, straight_pull_path(arm, 0.0, 0.1),
                                    options);
                 }),
                 "SleeveTrialOptions.rule.stall_distance = nan"));
  CHECK(contains(invalid_argument_message([&] {
                   ClothData<double> data(trial().model);
                   run_sleeve_trial(trial().model, data, trial().sleeve, SleeveArm<double>{},
                                    straight_pull_path(arm, 0.0, 0.1));
                 }),
                 "the arm has no axis"));
}

TEST_CASE("sleeve: the arm axis measures progress from the fist's tip", "[cloth][sleeve]") {
  const auto arm = t8_arm();
  REQUIRE(arm.axis.points().size() == 4);
  CHECK(arm.axis.points().front().x() == Approx(0.2998 + 0.05));
  CHECK(arm.pass_progress == Approx(0.05 + 0.0573));
  CHECK(arm.goal_progress == Approx(0.05 + 0.0573 + 0.2425));
  CHECK(arm.axis.project(V3(0.1, 0.3, 0.2)) == Approx(0.3498 - 0.1));
  CHECK(arm.axis.project(V3(0.5, 0, 0)) == Approx(-0.1502));  // ahead of the hand: negative
  CHECK(arm.axis.project(V3(-0.2, 0, 0)) == Approx(arm.goal_progress));
  const auto path = straight_pull_path(arm, 0.02, 0.1);
  REQUIRE(path.size() == 2);
  // 0.3 m beyond the tip; Y along the tool's y, left of the travel (−x): −y in this frame.
  CHECK((path[0].translation() - V3(0.6498, -0.02, 0.1)).norm() < 1e-12);
  CHECK((path[1].translation() - V3(0, -0.02, 0.1)).norm() < 1e-12);
  CHECK((path[0].linear().col(0) - V3(-1, 0, 0)).norm() < 1e-12);  // x: towards the elbow
  CHECK(path[0].linear().col(2).z() == Approx(1));                 // z: up
}

TEST_CASE("sleeve: rim encirclement on constructed loops", "[cloth][sleeve]") {
  const auto arm = t8_arm();
  CHECK(encircles(arm.axis, ring(24, 0.08, 0.2)));                // round the forearm
  CHECK(encircles(arm.axis, ring(24, 0.08, 0.1, 0.03, -0.04)));   // off-centre, still round it
  CHECK_FALSE(encircles(arm.axis, ring(24, 0.05, 0.2, 0, 0.2)));  // above the arm
  CHECK_FALSE(encircles(arm.axis, ring(24, 0.08, 0.6)));          // ahead of the fist: no crossing
  auto reversed = ring(24, 0.08, 0.2);
  std::reverse(reversed.begin(), reversed.end());
  CHECK(encircles(arm.axis, reversed));  // either orientation
  // A loop tilted 60° from the axis' normal plane still goes round it.
  auto tilted = ring(24, 0.08, 0);
  for (V3& p : tilted) p = Eigen::AngleAxisd(toorad::kPi / 3, V3::UnitY()) * p + V3(0.15, 0, 0);
  CHECK(encircles(arm.axis, tilted));
  // A collapsed loop (two strands on top of each other) encloses nothing.
  std::vector<V3> collapsed;
  for (int j = 0; j < 12; ++j) collapsed.emplace_back(0.2, 0, 0.1 - 0.02 * j);
  for (int j = 11; j >= 0; --j) collapsed.emplace_back(0.2, 0, 0.1 - 0.02 * j);
  CHECK_FALSE(encircles(arm.axis, collapsed));
}

TEST_CASE("sleeve: the outcome rule on constructed runs", "[cloth][sleeve]") {
  SleeveOutcomeRule<double> rule;
  rule.pass_progress = 0.1;
  rule.goal_progress = 0.35;
  // The tool from −0.1 to 0.35; the rim following `lag` behind, encircling from `encircled_from`.
  auto run = [&](double lag, double stop_at, double encircled_from, double force = 0.5) {
    std::vector<SleeveFrame<double>> frames;
    for (int f = 0; f <= 100; ++f) {
      SleeveFrame<double> fr;
      fr.tool_progress = -0.1 + 0.45 * f / 100;
      fr.rim_progress = std::min(fr.tool_progress - lag, stop_at);
      fr.encircled = fr.rim_progress >= encircled_from;
      fr.tool_force = force;
      fr.arm_force = fr.rim_progress > 0 ? 0.2 : 0;
      frames.push_back(fr);
    }
    return classify_sleeve(frames, rule);
  };
  const auto success = run(0.01, 1, 0.05);
  CHECK(success.outcome == SleeveOutcome::Success);
  CHECK(success.passed_hand);
  CHECK(success.encircled_at_hand);
  CHECK(success.reached_goal);
  CHECK(success.force_cost == 0);
  CHECK(run(0.01, 1, 0.5).outcome == SleeveOutcome::Missed);  // never round the arm
  const auto stuck = run(0.01, 0.2, 0.05);                    // stops at 0.2 while the tool goes on
  CHECK(stuck.outcome == SleeveOutcome::Caught);
  CHECK(stuck.stalled);
  CHECK(stuck.final_extra_lag == Approx(0.14));
  CHECK(run(0.01, 0.05, 0.0).outcome == SleeveOutcome::Caught);  // stuck on the fist, touching
  const auto pulled = run(0.01, 1, 0.05, 16);                    // arrives, but at 16 N
  CHECK(pulled.outcome == SleeveOutcome::Caught);
  CHECK(pulled.force_cost == Approx(15.0 / 9));
  CHECK(to_string(SleeveOutcome::Caught) == std::string("caught"));
}

TEST_CASE("sleeve: an outcome the rule has decided stays decided", "[cloth][sleeve]") {
  SleeveOutcomeRule<double> rule;
  rule.pass_progress = 0.1;
  rule.goal_progress = 0.35;
  // The constructed runs above, read frame by frame: the frame at which decided() first holds (or
  // -1), the outcome then, and the final outcome.
  struct Read {
    int decided_at = -1;
    SleeveOutcome then = SleeveOutcome::Missed, last = SleeveOutcome::Missed;
  };
  auto read = [&](double lag, double stop_at, double encircled_from, double force) {
    SleeveVerdictAccumulator<double> accumulator(rule);
    Read r;
    for (int f = 0; f <= 100; ++f) {
      SleeveFrame<double> fr;
      fr.tool_progress = -0.1 + 0.45 * f / 100;
      fr.rim_progress = std::min(fr.tool_progress - lag, stop_at);
      fr.encircled = fr.rim_progress >= encircled_from;
      fr.tool_force = f > 50 ? force : 0.5;
      fr.arm_force = fr.rim_progress > 0 ? 0.2 : 0;
      accumulator.add(fr);
      if (r.decided_at < 0 && accumulator.decided()) {
        r.decided_at = f;
        r.then = accumulator.verdict().outcome;
      }
    }
    r.last = accumulator.verdict().outcome;
    return r;
  };
  const Read success = read(0.01, 1, 0.05, 0.5);
  CHECK(success.last == SleeveOutcome::Success);
  CHECK(success.decided_at == -1);              // a success is only known at the end
  const Read missed = read(0.01, 1, 0.5, 0.5);  // past the hand (frame 47) without going round it
  CHECK(missed.decided_at == 47);
  CHECK(missed.then == SleeveOutcome::Missed);
  CHECK(missed.last == SleeveOutcome::Missed);
  const Read pulled = read(0.01, 1, 0.05, 16);  // round the hand, then 16 N from frame 51
  CHECK(pulled.decided_at == 51);
  CHECK(pulled.then == SleeveOutcome::Caught);
  CHECK(pulled.last == SleeveOutcome::Caught);
  const Read stuck = read(0.01, 0.2, 0.05, 0.5);  // stalls by its lag: known only at the end
  CHECK(stuck.decided_at == -1);
  CHECK(stuck.last == SleeveOutcome::Caught);
  const Read fist = read(0.01, 0.05, 0.0, 16);  // never past the hand: it may still pass
  CHECK(fist.decided_at == -1);
  CHECK(fist.last == SleeveOutcome::Caught);
}

TEST_CASE("sleeve: the paper's best offset succeeds (T8a)", "[cloth][sleeve][trial]") {
  const auto result = trial().run(0, 0.10);
  INFO("final rim progress " << result.verdict.final_rim_progress << ", extra lag " << result.verdict.final_extra_lag
                             << ", peak force " << result.verdict.peak_tool_force);
  CHECK(result.outcome() == SleeveOutcome::Success);
  CHECK_FALSE(result.tool_arm_collision);
  CHECK(result.verdict.peak_tool_force < 5);
  // Determinism: the same trial again, frame for frame, field by field and bit for bit (not one
  // memcmp of the frames: a frame's padding bytes after its bool are indeterminate).
  const auto again = trial().run(0, 0.10);
  REQUIRE(again.frames.size() == result.frames.size());
  const auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  int differing = 0;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    const SleeveFrame<double>& a = again.frames[i];
    const SleeveFrame<double>& b = result.frames[i];
    differing += !(same_bits(a.time, b.time) && same_bits(a.tool_progress, b.tool_progress) &&
                   same_bits(a.rim_progress, b.rim_progress) && a.encircled == b.encircled &&
                   same_bits(a.tool_force, b.tool_force) && same_bits(a.arm_force, b.arm_force));
  }
  CHECK(differing == 0);
}

TEST_CASE("sleeve: a far lateral offset misses (T8b)", "[cloth][sleeve][trial]") {
  // |Y| ≥ r_opening + r_fist + 0.05 m: the opening's radius (0.70 m / 2π) + 0.05 + 0.05.
  const double y = trial().parameters.armhole_perimeter / (2 * toorad::kPi) + 0.10;
  CHECK(trial().run(y, 0.10).outcome() == SleeveOutcome::Missed);
  CHECK(trial().run(-y, 0.10).outcome() == SleeveOutcome::Missed);
}

namespace {
/// The held counterpart of Trial::run: the tool holds the sleeve where the straight pull ends, and
/// the T8 arm starts as far back along its axis as the pull is long and moves forward along it at
/// `speed`, so the tool's path relative to the arm is the pull's.
SleeveTrialResult<double> held_run(double y, double z, double speed = 0.10) {
  const SleeveArm<double> arm = t8_arm();
  const auto path = straight_pull_path(arm, y, z);
  const V3 shift = path[1].translation() - path[0].translation();  // along the travel
  const double length = shift.norm();
  auto arm_at = [&](double t, SleeveArm<double>& moving) {
    const V3 offset = shift * (1 - std::min(1.0, speed * t / length));
    TaperedCapsule<double> limbs[2] = {arm.capsules[0], arm.capsules[1]};
    for (auto& c : limbs) {
      c.p0 += offset;
      c.p1 += offset;
    }
    repose_sleeve_arm(moving, limbs);
  };
  SleeveArm<double> start = arm;
  arm_at(0, start);
  ClothData<double> data(trial().model);
  SleeveTrialOptions<double> options;
  return run_held_sleeve_trial(trial().model, data, trial().sleeve, start, path[1], length / speed, arm_at, options);
}
}  // namespace

TEST_CASE("sleeve: an arm moving into a held sleeve gets the outcome of the equivalent pull",
          "[cloth][sleeve][trial]") {
  const auto held = held_run(0, 0.10);
  INFO("held: final rim progress " << held.verdict.final_rim_progress << ", extra lag " << held.verdict.final_extra_lag
                                   << ", peak force " << held.verdict.peak_tool_force);
  CHECK(held.outcome() == SleeveOutcome::Success);
  CHECK(held.frames.back().tool_progress == Approx(t8_arm().goal_progress).margin(1e-9));  // the tool ends at the goal
  const double y = trial().parameters.armhole_perimeter / (2 * toorad::kPi) + 0.10;
  CHECK(held_run(y, 0.10).outcome() == SleeveOutcome::Missed);
  CHECK(trial().run(y, 0.10).outcome() == SleeveOutcome::Missed);
  const auto again = held_run(0, 0.10);  // deterministic
  REQUIRE(again.frames.size() == held.frames.size());
  CHECK(again.verdict.final_rim_progress == held.verdict.final_rim_progress);
  CHECK(again.verdict.peak_tool_force == held.verdict.peak_tool_force);
}

TEST_CASE("sleeve: re-posing the arm follows its limbs without allocating", "[cloth][sleeve][alloc]") {
  SleeveArm<double> arm = t8_arm();
  const SleeveArm<double> bent =
      make_sleeve_arm<double>({make_tapered_capsule<double>(V3::Zero(), V3(0.2, 0.1372, 0), 0.0552, 0.0528),
                               make_tapered_capsule<double>(V3(0.2, 0.1372, 0), V3(0.25, 0.17, 0), 0.0528, 0.05)});
  long allocations = 0;
  {
    test::AllocScope scope;
    repose_sleeve_arm(arm, bent.capsules.data());
    allocations = scope.count();
  }
  CHECK(allocations == 0);
  REQUIRE(arm.axis.points().size() == bent.axis.points().size());
  for (std::size_t i = 0; i < arm.axis.points().size(); ++i) {
    CHECK((arm.axis.points()[i] - bent.axis.points()[i]).norm() < 1e-15);
    CHECK(arm.axis.arc_length(i) == Approx(bent.axis.arc_length(i)).margin(1e-15));
  }
  CHECK(arm.pass_progress == t8_arm().pass_progress);
}

TEST_CASE("sleeve: a held trial names bad input", "[cloth][sleeve][validation]") {
  using test::invalid_argument_message;
  auto contains = [](const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; };
  const SleeveArm<double> arm = t8_arm();
  ClothData<double> data(trial().model);
  auto still = [](double, SleeveArm<double>&) {};
  Iso3<double> X = Iso3<double>::Identity();
  CHECK(contains(
      invalid_argument_message([&] { run_held_sleeve_trial(trial().model, data, trial().sleeve, arm, X, 0.0, still); }),
      "duration = 0"));
  X.translation().x() = std::nan("");
  CHECK(contains(
      invalid_argument_message([&] { run_held_sleeve_trial(trial().model, data, trial().sleeve, arm, X, 1.0, still); }),
      "the tool pose is not finite"));
}

TEST_CASE("sleeve: a trial stopped once decided keeps its outcome and its frames so far", "[cloth][sleeve][trial]") {
  const double miss_y = trial().parameters.armhole_perimeter / (2 * toorad::kPi) + 0.10;
  for (const double y : {0.0, miss_y}) {
    INFO("y = " << y);
    const SleeveTrialResult<double> full = trial().run(y, 0.10);
    const SleeveTrialResult<double> cut = trial().run(y, 0.10, 0.10, true);
    CHECK(cut.outcome() == full.outcome());
    REQUIRE(cut.frames.size() <= full.frames.size());
    const std::size_t n = cut.frames.size();
    int differing = 0;  // the frames it ran are the full trial's, bit for bit
    for (std::size_t i = 0; i < n; ++i)
      differing += !(cut.frames[i].rim_progress == full.frames[i].rim_progress &&
                     cut.frames[i].tool_force == full.frames[i].tool_force &&
                     cut.frames[i].encircled == full.frames[i].encircled);
    CHECK(differing == 0);
    if (full.outcome() == SleeveOutcome::Success) {
      CHECK(n == full.frames.size());  // a success runs to the end: the same result
      CHECK(cut.verdict.force_cost == full.verdict.force_cost);
    } else {
      CHECK(full.outcome() == SleeveOutcome::Missed);
      CHECK(n < full.frames.size() * 3 / 4);  // it ends when the opening passes the hand
      CHECK(classify_sleeve(cut.frames, arm_outcome_rule(t8_arm(), SleeveOutcomeRule<double>{})).outcome ==
            SleeveOutcome::Missed);
    }
  }
}

TEST_CASE("sleeve: a tool at Z = 0.05 m collides with the arm (T8c)", "[cloth][sleeve][trial]") {
  CHECK(trial().run(0, 0.05).tool_arm_collision);
  CHECK_FALSE(trial().run(0.2, 0.10).tool_arm_collision);
}

/// Pulls the sleeve from (±y, z) side by side for `frames` frames and counts the frames at which
/// the two simulations are not exact mirror images of each other (x, z equal and y opposite for
/// every particle and its image, bit for bit); `touched` tells whether the sleeve met the arm.
template <class Scalar>
int mirror_mismatches(Scalar y, Scalar z, int frames, bool& touched) {
  using S3 = Vec<Scalar, 3>;
  const SleeveOptions<Scalar> parameters;
  const auto sleeve = make_sleeve(parameters);
  const ClothModel<Scalar> model(sleeve.mesh, parameters.cloth);
  const S3 elbow = S3::Zero(), wrist(Scalar(0.2425), 0, 0), fist(Scalar(0.2998), 0, 0);
  const auto arm = make_sleeve_arm<Scalar>({make_tapered_capsule<Scalar>(elbow, wrist, Scalar(0.0552), Scalar(0.0528)),
                                            make_tapered_capsule<Scalar>(wrist, fist, Scalar(0.0528), Scalar(0.05))});
  const auto path = straight_pull_path(arm, y, z), image_path = straight_pull_path(arm, -y, z);
  ClothData<Scalar> a(model), b(model);
  set_colliders(model, a, arm.capsules);
  set_colliders(model, b, arm.capsules);
  reset(model, a, path.front());
  reset(model, b, image_path.front());
  int mismatches = 0;
  for (int f = 1; f <= frames; ++f) {
    const Scalar travelled = Scalar(f) * Scalar(0.15) / Scalar(60);
    step(model, a, tool_pose_along(path, travelled));
    step(model, b, tool_pose_along(image_path, travelled));
    bool same = true;
    for (int i = 0; i < model.particle_count(); ++i) {
      const auto k = static_cast<std::size_t>(i), m = static_cast<std::size_t>(model.mirror()[k]);
      same = same && a.x[k] == b.x[m] && a.y[k] == -b.y[m] && a.z[k] == b.z[m];
    }
    mismatches += same ? 0 : 1;
    for (const auto& force : a.contact_forces) touched = touched || force.norm() > 0;
  }
  return mismatches;
}

TEST_CASE("sleeve: pulls from Y and -Y are exact mirror images (T8d)", "[cloth][sleeve][trial]") {
  // 3 s of pull from 0.3 m beyond the fist: the rim reaches the hand after 2 s and goes on over it.
  bool touched_double = false, touched_float = false;
  CHECK(mirror_mismatches<double>(0.04, 0.09, 180, touched_double) == 0);
  CHECK(mirror_mismatches<float>(0.04f, 0.09f, 180, touched_float) == 0);
  CHECK(touched_double);
  CHECK(touched_float);
  // The trial's verdicts agree too.
  CHECK(trial().run(0.03, 0.1).outcome() == trial().run(-0.03, 0.1).outcome());
}

TEST_CASE("sleeve: hanging from the tool it keeps its length and weighs on the tool", "[cloth][sleeve]") {
  // The production guard of T1 on the 1,150-particle sleeve: 3 s hanging at the default 15
  // substeps. Measured: mean |strain| ≤ 0.67 %, the worst single edge 10.5 % (rim edges next to the
  // jaw, which carry the loop; 3.8 % at 30 substeps).
  const Trial& t = trial();
  ClothData<double> data(t.model);
  double worst = 0, worst_mean = 0;
  for (int f = 0; f < 180; ++f) {
    step(t.model, data, data.X_WT);
    if (f < 60) continue;
    worst = std::max(worst, max_edge_strain(t.model, data));
    worst_mean = std::max(worst_mean, mean_edge_strain(t.model, data));
  }
  double free_mass = 0;
  for (int i = 0; i < t.model.particle_count(); ++i) {
    if (t.model.inverse_masses()[static_cast<std::size_t>(i)] > 0)
      free_mass += t.model.masses()[static_cast<std::size_t>(i)];
  }
  INFO("max strain " << worst << ", mean " << worst_mean << ", tool force " << data.tool_force.transpose());
  CHECK(worst_mean <= 0.01);
  CHECK(worst <= 0.15);
  CHECK(data.tool_force.norm() == Approx(free_mass * 9.81).epsilon(0.02));
}

// Hidden (cost ≈ 20 s of CPU in release): run by ctest only in optimized builds, see
// tests/CMakeLists.txt.
TEST_CASE("sleeve: outcomes on a 9 x 9 grid are mirror-symmetric and centred 0.10 m up (T8d T8f)",
          "[cloth][sleeve][.slow]") {
  const std::vector<double> ys = {-0.2, -0.15, -0.1, -0.05, 0, 0.05, 0.1, 0.15, 0.2};
  std::vector<double> zs;
  for (int j = 0; j < 9; ++j) zs.push_back(0.3 * j / 8);
  std::vector<SleeveOutcome> outcome(ys.size() * zs.size());
  ThreadPool pool(2);
  parallel_for(&pool, outcome.size(),
               [&](std::size_t k) { outcome[k] = trial().run(ys[k % 9], zs[k / 9], 0.15).outcome(); });
  int agree = 0, successes = 0;
  double centroid_z = 0;
  std::string map;
  for (std::size_t j = zs.size(); j-- > 0;) {
    for (std::size_t i = 0; i < ys.size(); ++i) {
      const SleeveOutcome o = outcome[j * 9 + i];
      agree += o == outcome[j * 9 + (8 - i)] ? 1 : 0;
      if (o == SleeveOutcome::Success) {
        ++successes;
        centroid_z += zs[j];
      }
      map += o == SleeveOutcome::Success ? 'S' : o == SleeveOutcome::Caught ? 'c' : '.';
    }
    map += '\n';
  }
  INFO("Z from 0.3 (top) to 0, Y from -0.2 to 0.2:\n" << map);
  REQUIRE(successes > 0);
  centroid_z /= successes;
  INFO("mirror agreement " << agree << "/81, success centroid Z " << centroid_z);
  // The goal is ≥ 95 % (77/81). Measured 81/81: the simulations are exact mirror images (see
  // T8d above); only the verdict's sums over the rim run in a different order on the two sides.
  CHECK(agree >= 77);
  CHECK(std::abs(centroid_z - 0.10) <= 0.03);
}
