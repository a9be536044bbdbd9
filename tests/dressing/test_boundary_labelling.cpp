// Labelling near the failures: the rounds follow their rule (recomputed here by brute force from
// the labels), the rows are the same for any thread count, and bad options are named.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/latin_hypercube.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/dressing/boundary_labelling.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/profile_json.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

/// The built-in person's left forearm with short, quick trials (a fast pull, a short settle,
/// decided trials cut short): the labels differ from the shipped maps', the rules do not.
struct LabellingScene {
  Profile profile = default_profile();
  SleeveLabeller<double> labeller;
  Eigen::Matrix<double, 4, Eigen::Dynamic> sample;
  LabellingScene()
      : labeller(HumanModel<double>(profile.body), profile.rom(Side::Left),
                 profile.wheelchair ? std::optional<Wheelchair<double>>(*profile.wheelchair) : std::nullopt, Side::Left,
                 SubtaskKind::Forearm, SleeveOptions<double>{}, quick()),
        sample(latin_hypercube<double, 4>(profile.rom(Side::Left).lower.coeffs(),
                                          profile.rom(Side::Left).upper.coeffs(), 120, 3)) {}
  static SleeveTrialOptions<double> quick() {
    SleeveTrialOptions<double> o;
    o.speed = 0.6;
    o.settle_time = 0.25;
    o.stop_when_decided = true;
    return o;
  }
};

const LabellingScene& labelling_scene() {
  static const LabellingScene s;
  return s;
}

double sample_distance(const Eigen::Matrix<double, 4, Eigen::Dynamic>& s, int i, int j) {
  return (s.col(i) - s.col(j)).norm();
}

}  // namespace

TEST_CASE("dressing: labelling near the failures follows its rounds", "[dressing][labelling]") {
  const LabellingScene& sc = labelling_scene();
  BoundaryLabellingOptions options;
  options.stride = 3;
  options.radius = 40 * kPi / 180;  // wide, so that a sample of 120 has later rounds
  ThreadPool pool(2);
  const BoundaryLabelling<double> r = label_near_failures(sc.labeller, sc.sample, options, &pool);
  const auto n = static_cast<int>(sc.sample.cols());
  REQUIRE(static_cast<int>(r.rows.size()) == n);

  // The samples that pass the checks, and the labels of the others.
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    const std::optional<ConfigurationLabel> ruled_out = sc.labeller.check(ArmAngles<double>(sc.sample.col(i)));
    if (!ruled_out) {
      candidates.push_back(i);
      continue;
    }
    CHECK(r.rows[static_cast<std::size_t>(i)].label == *ruled_out);
    CHECK(r.rows[static_cast<std::size_t>(i)].peak_force == 0);
  }
  CHECK(r.feasible == static_cast<int>(candidates.size()));
  REQUIRE(r.feasible > 10);

  // The rounds again, by brute force over the labels the run gave.
  auto label_of = [&](int i) { return r.rows[static_cast<std::size_t>(i)].label; };
  std::set<int> trialled;
  std::vector<int> round, rounds;
  for (std::size_t k = 0; k < candidates.size(); k += 3) round.push_back(candidates[k]);
  while (!round.empty()) {
    rounds.push_back(static_cast<int>(round.size()));
    for (int i : round) {
      CHECK(simulated(label_of(i)));
      trialled.insert(i);
    }
    round.clear();
    for (int i : candidates) {
      if (trialled.count(i)) continue;
      bool near = false;
      for (int j : trialled)
        near =
            near || (label_of(j) != ConfigurationLabel::Success && sample_distance(sc.sample, i, j) <= options.radius);
      if (near) round.push_back(i);
    }
  }
  CHECK(r.round_trials == rounds);
  CHECK(r.trials() == static_cast<int>(trialled.size()));
  CHECK(rounds.size() >= 2);  // the case has failures with untrialled neighbours
  int failures = 0;
  for (int i : candidates) {
    const bool has_trial = label_of(i) != ConfigurationLabel::NotTrialled;
    CHECK(has_trial == (trialled.count(i) == 1));  // a candidate without a trial is NotTrialled
    CHECK(simulated(label_of(i)) == has_trial);
    failures += has_trial && label_of(i) != ConfigurationLabel::Success;
  }
  CHECK(failures > 0);
  CHECK(r.trials() < r.feasible);

  // The same rows on one thread.
  const BoundaryLabelling<double> serial = label_near_failures(sc.labeller, sc.sample, options);
  CHECK(serial.round_trials == r.round_trials);
  int differing = 0;
  for (int i = 0; i < n; ++i) {
    const LabelledConfiguration<double>& a = r.rows[static_cast<std::size_t>(i)];
    const LabelledConfiguration<double>& b = serial.rows[static_cast<std::size_t>(i)];
    differing += !(a.label == b.label && a.peak_force == b.peak_force && a.force_cost == b.force_cost &&
                   a.a.coeffs() == b.a.coeffs());
  }
  CHECK(differing == 0);
  CHECK(boundary_labelling_sampler(options).find("near_failures stride=3 radius=0.698") != std::string::npos);
}

TEST_CASE("dressing: labelling near the failures refuses bad options", "[dressing][labelling][validation]") {
  const LabellingScene& sc = labelling_scene();
  BoundaryLabellingOptions options;
  options.stride = 0;
  CHECK(toorad::test::invalid_argument_message([&] {
          (void)label_near_failures(sc.labeller, sc.sample, options);
        }).find("BoundaryLabellingOptions.stride = 0: must be >= 1") != std::string::npos);
  options.stride = 2;
  options.radius = std::nan("");
  CHECK(toorad::test::invalid_argument_message([&] {
          (void)label_near_failures(sc.labeller, sc.sample, options);
        }).find("BoundaryLabellingOptions.radius = nan: must be finite and > 0") != std::string::npos);
  Eigen::Matrix<double, 4, Eigen::Dynamic> bad = sc.sample.leftCols(3);
  bad(1, 2) = std::nan("");
  CHECK(toorad::test::invalid_argument_message([&] {
          (void)label_near_failures(sc.labeller, bad, BoundaryLabellingOptions{});
        }).find("SleeveLabeller.check: a = (") != std::string::npos);
}
