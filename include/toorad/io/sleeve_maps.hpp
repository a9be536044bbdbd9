#pragma once
/// @file
/// Loading a person's sleeve maps from a folder of feasibility datasets (the CSV files that
/// label_configurations writes, io/feasibility_dataset.hpp).
///
/// File names: `<dir>/<profile>-left-<kind>.csv`, kind = all, forearm, upper_arm, and
/// forearm_held for the held sleeve's map (dressing/held_sleeve.hpp), which is loaded when the
/// profile's sequences hold a sleeve out (profile_holds_sleeve_out). Maps are labelled
/// on the left arm; arm angles are mirror-symmetric, so a map serves both arms of a symmetric
/// model. When a profile has no map of its own in `dir`, the 50th-percentile profile's map (the
/// one toorad ships, examples/data/feasibility/) is used, and the result says so. A profile name
/// with a folder separator or a leading dot never names a file. Every map must have been labelled
/// with the garment planned for (its header's sleeve_hash): a garment changes every label, so a
/// map of another garment is refused, never used.

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "toorad/body/profile.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/dressing/garment.hpp"
#include "toorad/dressing/sleeve_maps.hpp"
#include "toorad/io/feasibility_dataset.hpp"
#include "toorad/io/garment_json.hpp"
#include "toorad/io/profile_json.hpp"

namespace toorad {

/// What load_sleeve_maps found.
struct SleeveMapsResult {
  SleeveMaps maps;                 ///< one map per subtask kind
  std::vector<std::string> files;  ///< the file of each map, in the order all, forearm, upper_arm, forearm_held
  /// One line per map labelled for another body model than the profile's (model_hash differs):
  /// the plan is then made with a map that is not personalized.
  std::vector<std::string> notes;
};

/// The name of the shipped maps' profile, used when a profile has no maps of its own.
inline constexpr const char* kSharedSleeveMapProfile = "50th-percentile";

/// Whether a profile's name can name its own map files: not empty, no folder separator, no leading
/// dot (so never a hidden, parent or other folder's file).
inline bool names_map_files(const std::string& profile) noexcept {
  return !profile.empty() && profile.find_first_of("/\\") == std::string::npos && profile[0] != '.';
}

/// The file of `profile`'s map of `kind` put on with `assistance` in `dir` (see the file comment).
inline std::string sleeve_map_file(const std::string& dir, const std::string& profile, SubtaskKind kind,
                                   Assistance assistance = Assistance::Pull) {
  const std::string held = assistance == Assistance::HoldOut ? std::string(kHeldSuffix) : std::string();
  return dir + "/" + profile + "-left-" + to_string(kind) + held + ".csv";
}

/// Whether the planner's sequences for `profile` (assisted_sequences) hold a sleeve out anywhere,
/// so that the held sleeve's map is needed.
inline bool profile_holds_sleeve_out(const Profile& profile) {
  for (const std::vector<Subtask>& sequence : assisted_sequences(profile.subtask_sequences, profile.assistance))
    for (const Subtask& s : sequence)
      if (s.assistance == Assistance::HoldOut) return true;
  return false;
}

/// The maps load_sleeve_maps reads for `profile`, in order: (kind, assistance).
inline std::vector<std::pair<SubtaskKind, Assistance>> profile_sleeve_map_kinds(const Profile& profile) {
  std::vector<std::pair<SubtaskKind, Assistance>> kinds = {{SubtaskKind::WholeArm, Assistance::Pull},
                                                           {SubtaskKind::Forearm, Assistance::Pull},
                                                           {SubtaskKind::UpperArm, Assistance::Pull}};
  if (profile_holds_sleeve_out(profile)) kinds.emplace_back(SubtaskKind::Forearm, Assistance::HoldOut);
  return kinds;
}

/// Loads the sleeve maps of `profile` for `garment` from `dir` (see the file comment): the three
/// kinds pulled, and the held forearm's when the profile holds a sleeve out.
/// @throws InvalidArgument naming the file if one cannot be read, is malformed, holds another
///         subtask kind, the other assistance's trials (a pull's map for a held sleeve or the other
///         way round) or the right arm's labels (the name says left), is not complete (fewer rows
///         than its sample: a file cut short — even at a line end — or one shard of several, which
///         would silently change the plan's scores), was labelled with another garment's sleeve
///         (naming both garments) or has no simulated row.
inline SleeveMapsResult load_sleeve_maps(const std::string& dir, const Profile& profile, const Garment& garment = {}) {
  SleeveMapsResult result;
  const std::string hash = model_hash(profile);
  const std::string sleeve = garment_sleeve_hash(garment);
  for (const auto& [kind, assistance] : profile_sleeve_map_kinds(profile)) {
    // A profile's own map only under a plain file name.
    std::string path =
        sleeve_map_file(dir, names_map_files(profile.name) ? profile.name : kSharedSleeveMapProfile, kind, assistance);
    if (!std::filesystem::exists(path)) path = sleeve_map_file(dir, kSharedSleeveMapProfile, kind, assistance);
    TOORAD_CHECK(assistance == Assistance::Pull || std::filesystem::exists(path), path,
                 ": no map of the held sleeve (the profile holds a sleeve out; label_configurations --subtask "
                 "forearm --assistance hold_out makes one)");
    const FeasibilityDataset d = load_feasibility_dataset(path);
    TOORAD_CHECK(d.header.kind == kind, path, ": holds the ", to_string(d.header.kind), " subtask, expected ",
                 to_string(kind));
    TOORAD_CHECK(d.header.assistance == assistance, path, ": holds ", to_string(d.header.assistance),
                 " trials, expected ", to_string(assistance), " trials");
    TOORAD_CHECK(d.header.side == Side::Left, path, ": holds labels of the ", to_string(d.header.side),
                 " arm; sleeve maps are labelled on the left arm");
    TOORAD_CHECK(d.rows.size() == static_cast<std::size_t>(d.header.samples), path, ": holds ", d.rows.size(),
                 " of its sample's ", d.header.samples,
                 " rows: a cut or partial file (running label_configurations on it again, or --merge of every "
                 "shard, completes it)");
    TOORAD_CHECK(d.header.sleeve_hash == sleeve, path, ": was labelled with the sleeve of garment '",
                 detail::printable(d.header.garment), "' (sleeve hash ", d.header.sleeve_hash, "), not of '",
                 detail::printable(garment.name), "' (", sleeve,
                 "): a garment changes every label (label its maps, or pass the folder of its maps)");
    if (d.header.model_hash != hash)
      result.notes.push_back(path + " was labelled for model " + d.header.model_hash + ", this profile's model is " +
                             hash + " (label_configurations --profile makes a personalized map)");
    result.maps.set(kind, std::make_shared<const SleeveMap>(make_sleeve_map(d)), assistance);
    result.files.push_back(path);
  }
  return result;
}

}  // namespace toorad
