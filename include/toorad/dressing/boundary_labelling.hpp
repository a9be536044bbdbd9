#pragma once
/// @file
/// Labelling a sample for a sleeve map with cloth trials spent near the failures
/// (docs/dressing.md, "Sleeve maps in minutes").
///
/// The planner asks a sleeve map one question: does any labelled neighbour within 7.5° carry a
/// failure (Caught, Missed)? A success label only grades how far a vetoed configuration is from
/// passing, and an empty ball passes (RadiusNeighborsClassifier::passes_veto). So the trials that
/// decide the map are those of the failures and of their surroundings; far from every failure,
/// more successes change no decision. The labelling runs in rounds over one sample (the same
/// Latin hypercube a full labelling would trial everywhere):
///  - every sample gets the person's geometric checks (SleeveLabeller::check); one that fails a
///    check gets that label without a trial, as in a full labelling;
///  - round 0: every `stride`-th sample that passes the checks (in index order) gets a trial;
///  - round r > 0: every untrialled sample that passes the checks and lies within `radius` of a
///    failure trialled in an earlier round gets a trial; the rounds end when one adds none.
/// Samples that pass the checks but never come near a failure are labelled NotTrialled: the map
/// leaves them out and judges their neighbourhood by the trials around it. Each round's set is
/// a function of the earlier rounds' labels, and every trial a function of its sample alone, so
/// the labels are the same bytes for any thread count and any process count.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/dressing/sleeve_labeller.hpp"
#include "toorad/neighbors/radius_classifier.hpp"

namespace toorad {

/// Settings of label_near_failures. The default radius is twice the sleeve map's 7.5°: the flood
/// then crosses from one failure to any other whose veto ball touches its own.
struct BoundaryLabellingOptions {
  int stride = 32;                 ///< round 0 trials every stride-th sample that passes the checks
  double radius = 15 * kPi / 180;  ///< later rounds trial the samples this close to a failure [rad]
};

/// @throws InvalidArgument naming the field unless stride ≥ 1 and radius is finite and > 0.
inline void validate_boundary_labelling(const BoundaryLabellingOptions& o) {
  TOORAD_CHECK(o.stride >= 1, "BoundaryLabellingOptions.stride = ", o.stride, ": must be >= 1");
  TOORAD_CHECK(std::isfinite(o.radius) && o.radius > 0, "BoundaryLabellingOptions.radius = ", o.radius,
               ": must be finite and > 0");
}

/// What label_near_failures gave: per sample index its row (NotTrialled for a sample that passed
/// the checks but got no trial), and how the trials fell into rounds.
template <class Scalar>
struct BoundaryLabelling {
  std::vector<LabelledConfiguration<Scalar>> rows;  ///< one per sample column
  int feasible = 0;                                 ///< samples that passed the checks
  std::vector<int> round_trials;                    ///< trials per round, round 0 first
  /// Cloth trials run in all.
  int trials() const noexcept {
    int n = 0;
    for (int t : round_trials) n += t;
    return n;
  }
};

/// The sampler text a dataset labelled this way records in its header (what produced its rows),
/// e.g. "latin_hypercube near_failures stride=32 radius=0.26179938779914941" for the defaults.
inline std::string boundary_labelling_sampler(const BoundaryLabellingOptions& o) {
  char text[96];
  std::snprintf(text, sizeof text, "latin_hypercube near_failures stride=%d radius=%.17g", o.stride, o.radius);
  return text;
}

/// Labels the columns of `sample` (arm configurations [rad], index order) as the file comment
/// says, the trials of a round on `pool` and, with a `group` of processes, split over them (every
/// process ends with every label). `progress` is told of each round's trials as they finish
/// (stage "label", detail "round r", from the calling thread). The labeller's trial options
/// apply: with stop_when_decided a decided trial ends early (the same label, fewer frames).
/// Deterministic: the same rows for any pool size and any group size.
/// @throws InvalidArgument for invalid options or a non-finite sample.
/// Allocation: the rows, a classifier of the failures per round, one ClothData per trial.
/// Complexity: one geometric check per sample, then the trials (≈ 0.3–0.7 s each), over the pool.
template <class Scalar>
BoundaryLabelling<Scalar> label_near_failures(const SleeveLabeller<Scalar>& labeller,
                                              const Eigen::Matrix<Scalar, 4, Eigen::Dynamic>& sample,
                                              const BoundaryLabellingOptions& options, ThreadPool* pool = nullptr,
                                              const ProcessGroup* group = nullptr,
                                              const ProgressCallback& progress = {}) {
  validate_boundary_labelling(options);
  const auto n = static_cast<std::size_t>(sample.cols());
  BoundaryLabelling<Scalar> out;
  out.rows.resize(n);
  std::vector<int> candidates;  // samples that passed the checks and have no trial yet
  for (std::size_t i = 0; i < n; ++i) {
    LabelledConfiguration<Scalar>& row = out.rows[i];
    row.a = ArmAngles<Scalar>(sample.col(static_cast<Eigen::Index>(i)));
    const std::optional<ConfigurationLabel> ruled_out = labeller.check(row.a);
    row.label = ruled_out ? *ruled_out : ConfigurationLabel::NotTrialled;
    if (!ruled_out) candidates.push_back(static_cast<int>(i));
  }
  out.feasible = static_cast<int>(candidates.size());

  std::vector<int> round;
  for (std::size_t k = 0; k < candidates.size(); k += static_cast<std::size_t>(options.stride))
    round.push_back(candidates[k]);
  std::vector<LabelledConfiguration<Scalar>> labelled;
  std::vector<int> failures;
  const auto t0 = std::chrono::steady_clock::now();
  // Trials go out in chunks of 32 per thread, so that progress is told between them from this
  // thread; the chunks change nothing in the labels, and each costs at most one trial's wait.
  const std::size_t chunk = std::size_t(32) * static_cast<std::size_t>(pool ? pool->size() : 1) *
                            static_cast<std::size_t>(group ? group->size() : 1);
  while (!round.empty()) {
    const std::string detail = "round " + std::to_string(out.round_trials.size());
    labelled.resize(round.size());
    std::vector<LabelledConfiguration<Scalar>> part;
    for (std::size_t begin = 0; begin < round.size(); begin += chunk) {
      const std::size_t count = std::min(chunk, round.size() - begin);
      parallel_map(
          pool, group, count,
          [&](std::size_t k) {
            ClothData<Scalar> data(labeller.cloth_model());
            return labeller.label(ArmAngles<Scalar>(sample.col(round[begin + k])), data);
          },
          part);
      std::copy(part.begin(), part.end(), labelled.begin() + static_cast<std::ptrdiff_t>(begin));
      report_progress(
          progress, {"label", detail, static_cast<std::int64_t>(begin + count), static_cast<std::int64_t>(round.size()),
                     std::numeric_limits<double>::quiet_NaN(), toorad::detail::seconds_since(t0)});
    }
    for (std::size_t k = 0; k < round.size(); ++k) {
      out.rows[static_cast<std::size_t>(round[k])] = labelled[k];
      if (labelled[k].label != ConfigurationLabel::Success) failures.push_back(round[k]);
    }
    out.round_trials.push_back(static_cast<int>(round.size()));

    // The next round: the untrialled candidates within `radius` of a failure so far.
    round.clear();
    if (failures.empty()) break;
    Eigen::Matrix<Scalar, 4, Eigen::Dynamic> points(4, static_cast<Eigen::Index>(failures.size()));
    for (std::size_t j = 0; j < failures.size(); ++j)
      points.col(static_cast<Eigen::Index>(j)) = sample.col(failures[j]);
    RadiusNeighborsClassifier<Scalar, 4> near(static_cast<Scalar>(options.radius), Weights::Uniform, std::nullopt);
    near.fit(points, std::vector<int>(failures.size(), 1));
    for (int i : candidates)
      if (out.rows[static_cast<std::size_t>(i)].label == ConfigurationLabel::NotTrialled &&
          near.count_neighbors(Vec<Scalar, 4>(sample.col(i))) > 0)
        round.push_back(i);
  }
  return out;
}

}  // namespace toorad
