#pragma once
/// @file
/// A new person's sleeve maps in minutes: the three feasibility datasets of a profile's left arm
/// labelled near the failures (dressing/boundary_labelling.hpp) and written where
/// load_sleeve_maps finds them (docs/dressing.md, "Sleeve maps in minutes").

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "toorad/body/human_model.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/latin_hypercube.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/core/version.hpp"
#include "toorad/dressing/boundary_labelling.hpp"
#include "toorad/dressing/sleeve_labeller.hpp"
#include "toorad/io/feasibility_dataset.hpp"
#include "toorad/io/profile_json.hpp"
#include "toorad/io/sleeve_maps.hpp"

namespace toorad {

/// Settings of a personalized labelling: the sample (the shipped maps': 16,000 Latin-hypercube
/// samples, seed 1) and where the trials go (BoundaryLabellingOptions' defaults: on the
/// 50th-percentile person they find the failures a labelling of every sample finds, at about a
/// third of its trials; docs/dressing.md, "Sleeve maps in minutes").
struct PersonalMapOptions {
  int samples = 16000;
  std::uint64_t seed = 1;
  BoundaryLabellingOptions near_failures;
  Garment garment;  ///< whose sleeve the trials pull (default: the hospital gown)
};

/// The labeller of `profile`'s `side` for `kind` (its body, range of motion and wheelchair), with
/// `garment`'s sleeve and checks (garment_checks), `trial` and `assistance` (the hold-out
/// options' defaults).
/// @throws InvalidArgument from SleeveLabeller.
inline SleeveLabeller<double> profile_sleeve_labeller(const Profile& profile, Side side, SubtaskKind kind,
                                                      const SleeveTrialOptions<double>& trial = {},
                                                      const Garment& garment = {},
                                                      Assistance assistance = Assistance::Pull) {
  std::optional<Wheelchair<double>> chair;
  if (profile.wheelchair) chair.emplace(*profile.wheelchair);
  return SleeveLabeller<double>(HumanModel<double>(profile.body), profile.rom(side), std::move(chair), side, kind,
                                garment.sleeve, trial, garment_checks(garment), assistance);
}

/// The Latin-hypercube sample over `side`'s range-of-motion box that a dataset's indices refer to.
inline Eigen::Matrix<double, 4, Eigen::Dynamic> profile_sample(const Profile& profile, Side side, int samples,
                                                               std::uint64_t seed) {
  return latin_hypercube<double, 4>(profile.rom(side).lower.coeffs(), profile.rom(side).upper.coeffs(), samples, seed);
}

/// The header of `profile`'s dataset of `kind` on `side` for `samples` samples of `seed`, written
/// with `sampler`, of `garment`'s sleeve put on with `assistance`.
inline FeasibilityDatasetHeader profile_dataset_header(const Profile& profile, Side side, SubtaskKind kind, int samples,
                                                       std::uint64_t seed,
                                                       const std::string& sampler = "latin_hypercube",
                                                       const Garment& garment = {},
                                                       Assistance assistance = Assistance::Pull) {
  FeasibilityDatasetHeader h;
  h.profile = profile.name;
  h.model_hash = model_hash(profile);
  h.side = side;
  h.kind = kind;
  h.samples = samples;
  h.seed = seed;
  h.sampler = sampler;
  h.toorad = kVersion;
  h.garment = garment.name;
  h.sleeve_hash = garment_sleeve_hash(garment);
  h.assistance = assistance;
  return h;
}

/// Labels `profile`'s left-arm dataset of `kind` put on with `assistance` near the failures (trials cut short once
/// decided: the same labels; their force columns cover the pull up to the decision), on `pool`
/// and over `group`. Deterministic: the same dataset for any thread and process count.
/// @throws InvalidArgument for invalid options.
/// Allocation: the dataset. Complexity: label_near_failures over options.samples samples.
inline FeasibilityDataset label_personal_dataset(const Profile& profile, SubtaskKind kind,
                                                 const PersonalMapOptions& options, ThreadPool* pool = nullptr,
                                                 const ProcessGroup* group = nullptr,
                                                 const ProgressCallback& progress = {},
                                                 Assistance assistance = Assistance::Pull) {
  SleeveTrialOptions<double> trial;
  trial.stop_when_decided = true;
  const SleeveLabeller<double> labeller =
      profile_sleeve_labeller(profile, Side::Left, kind, trial, options.garment, assistance);
  const Eigen::Matrix<double, 4, Eigen::Dynamic> sample =
      profile_sample(profile, Side::Left, options.samples, options.seed);
  const BoundaryLabelling<double> labelled =
      label_near_failures(labeller, sample, options.near_failures, pool, group, progress);
  FeasibilityDataset d;
  d.header = profile_dataset_header(profile, Side::Left, kind, options.samples, options.seed,
                                    boundary_labelling_sampler(options.near_failures), options.garment, assistance);
  for (std::size_t i = 0; i < labelled.rows.size(); ++i) d.rows.emplace(static_cast<int>(i), labelled.rows[i]);
  return d;
}

/// What personalize_sleeve_maps did.
struct PersonalMapsResult {
  SleeveMapsResult maps;              ///< the maps, loaded back from `dir`
  std::vector<std::string> labelled;  ///< files it labelled
  std::vector<std::string> reused;    ///< files already in `dir` for this profile and these options
  int trials = 0;                     ///< cloth trials run for the labelled files
};

/// Labels the sleeve maps of `profile` (whose name names_map_files) into `dir` (created if
/// missing) as `<profile>-left-<kind>.csv` (and the held sleeve's, `-left-forearm_held.csv`, when
/// the profile holds a sleeve out: profile_sleeve_map_kinds), each written whole to `<file>.partial` and then
/// renamed, so that a map file never holds part of a dataset; a file
/// already there with the header these options give is used as it is. Then loads them
/// (load_sleeve_maps). With a group, rank 0 writes and every rank loads: `dir` must be one folder
/// for all of them (one machine, or a shared file system).
/// @throws InvalidArgument for an unusable profile name, or a file in `dir` with another header
///         (naming it and both headers: remove it, or choose another folder);
///         std::runtime_error if a file cannot be written.
inline PersonalMapsResult personalize_sleeve_maps(const Profile& profile, const std::string& dir,
                                                  const PersonalMapOptions& options, ThreadPool* pool = nullptr,
                                                  const ProcessGroup* group = nullptr,
                                                  const ProgressCallback& progress = {}) {
  TOORAD_CHECK(names_map_files(profile.name), "personalize_sleeve_maps: the profile name '", profile.name,
               "' cannot name a map file");
  validate_boundary_labelling(options.near_failures);
  PersonalMapsResult result;
  const bool writes = group == nullptr || group->rank() == 0;
  if (writes) std::filesystem::create_directories(dir);
  for (const auto& [kind, assistance] : profile_sleeve_map_kinds(profile)) {
    const std::string path = sleeve_map_file(dir, profile.name, kind, assistance);
    const FeasibilityDatasetHeader header =
        profile_dataset_header(profile, Side::Left, kind, options.samples, options.seed,
                               boundary_labelling_sampler(options.near_failures), options.garment, assistance);
    if (std::filesystem::exists(path)) {
      const FeasibilityDataset existing = load_feasibility_dataset(path);
      TOORAD_CHECK(existing.header == header, path, ": was written for '",
                   feasibility_dataset_header_line(existing.header), "', not for '",
                   feasibility_dataset_header_line(header), "' (remove it, or choose another folder)");
      result.reused.push_back(path);
      continue;
    }
    const std::string kind_name = to_string(Subtask{Side::Left, kind, assistance}).substr(5);  // "forearm_held", …
    const ProgressCallback told = [&](const ProgressEvent& e) {  // the detail names the map
      ProgressEvent named = e;
      const std::string detail = kind_name + " " + std::string(e.detail);
      named.detail = detail;
      report_progress(progress, named);
    };
    const FeasibilityDataset d =
        label_personal_dataset(profile, kind, options, pool, group, progress ? told : ProgressCallback(), assistance);
    for (const auto& entry : d.rows) result.trials += simulated(entry.second.label) ? 1 : 0;
    if (writes) {
      const std::string temporary = path + ".partial";
      {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << feasibility_dataset_text(d);
        if (!out.good()) throw std::runtime_error("cannot write '" + temporary + "'");
      }
      std::filesystem::rename(temporary, path);
    }
    result.labelled.push_back(path);
  }
  if (group && group->size() > 1) (void)group->any(false);  // every rank waits for rank 0's files
  result.maps = load_sleeve_maps(dir, profile, options.garment);
  return result;
}

}  // namespace toorad
