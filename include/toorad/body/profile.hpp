#pragma once
/// @file
/// A person's profile: the body measurements, both arms' range of motion, which arms the robot
/// dresses and in which order, the candidate subtask sequences and the wheelchair. The file format
/// is in io/profile_json.hpp.

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toorad/body/measurements.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Which ways of putting a sleeve on suit the person (TOORAD §6.2): the robot pulls it (the
/// default), the person puts each forearm through a sleeve the robot holds out (the robot pulls the
/// rest: dressing/held_sleeve.hpp), or either, whichever plans better.
enum class AssistanceChoice { Pull, HoldOut, Either };

/// "pull", "hold_out" or "either" (the profile's spelling).
constexpr const char* to_string(AssistanceChoice c) noexcept {
  return c == AssistanceChoice::Pull ? "pull" : c == AssistanceChoice::HoldOut ? "hold_out" : "either";
}

/// The choice named "pull", "hold_out" or "either"; nullopt for any other text.
constexpr std::optional<AssistanceChoice> parse_assistance_choice(std::string_view name) noexcept {
  for (AssistanceChoice c : {AssistanceChoice::Pull, AssistanceChoice::HoldOut, AssistanceChoice::Either})
    if (name == to_string(c)) return c;
  return std::nullopt;
}

/// A person's profile (validated when read from a file: io/profile_json.hpp).
struct Profile {
  std::string name;
  BodyMeasurements<double> body;
  RangeOfMotion<double> left_rom;
  RangeOfMotion<double> right_rom;
  std::vector<Side> dress = {Side::Left, Side::Right};  ///< arms the robot dresses, in order
  std::vector<std::vector<Subtask>> subtask_sequences;  ///< candidates for the planner's top level
  std::optional<WheelchairDimensions<double>> wheelchair = WheelchairDimensions<double>{};
  AssistanceChoice assistance = AssistanceChoice::Pull;  ///< which sequences the planner gets (assisted_sequences)

  const RangeOfMotion<double>& rom(Side side) const noexcept { return side == Side::Left ? left_rom : right_rom; }
};

/// The two sequences a profile gets when it names none: each dressed arm whole, in `dress` order,
/// and each dressed arm as forearm then upper arm.
inline std::vector<std::vector<Subtask>> default_subtask_sequences(const std::vector<Side>& dress) {
  std::vector<Subtask> whole, split;
  for (Side side : dress) {
    whole.push_back({side, SubtaskKind::WholeArm});
    split.push_back({side, SubtaskKind::Forearm});
    split.push_back({side, SubtaskKind::UpperArm});
  }
  return {whole, split};
}

/// The sequences that alternate the arms (the paper's participants' suggestion, §6.2), for two arms
/// in `dress` order a then b: a's forearm, b's forearm, then the upper arms in either order
/// (a_forearm b_forearm a_upper_arm b_upper_arm, a_forearm b_forearm b_upper_arm a_upper_arm), and
/// a's forearm, b whole, a's upper arm. None for one arm.
inline std::vector<std::vector<Subtask>> alternating_subtask_sequences(const std::vector<Side>& dress) {
  if (dress.size() != 2) return {};
  const Subtask af{dress[0], SubtaskKind::Forearm}, au{dress[0], SubtaskKind::UpperArm};
  const Subtask bf{dress[1], SubtaskKind::Forearm}, bu{dress[1], SubtaskKind::UpperArm};
  const Subtask ball{dress[1], SubtaskKind::WholeArm};
  return {{af, bf, au, bu}, {af, bf, bu, au}, {af, ball, au}};
}

/// The candidate sequences for `choice` from `sequences` (the profile's, as listed):
///  - Pull: `sequences` as they are;
///  - HoldOut: each sequence that has a pulled forearm subtask with every forearm held
///    (left_forearm → left_forearm_held); sequences without one are left out, since the person
///    asked to put the forearms through a held sleeve;
///  - Either: `sequences`, then for each sequence with pulled forearm subtasks every way of holding
///    one or more of them (1 or 3 more per sequence for one or two forearms).
/// A sequence already listed is not added again; the order is that of `sequences`.
inline std::vector<std::vector<Subtask>> assisted_sequences(const std::vector<std::vector<Subtask>>& sequences,
                                                            AssistanceChoice choice) {
  if (choice == AssistanceChoice::Pull) return sequences;
  std::vector<std::vector<Subtask>> out;
  auto add = [&](const std::vector<Subtask>& s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  };
  if (choice == AssistanceChoice::Either)
    for (const std::vector<Subtask>& s : sequences) add(s);
  for (const std::vector<Subtask>& s : sequences) {
    std::vector<std::size_t> forearms;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k].kind == SubtaskKind::Forearm && s[k].assistance == Assistance::Pull) forearms.push_back(k);
    const unsigned all = (1u << forearms.size()) - 1;
    for (unsigned held = choice == AssistanceChoice::HoldOut ? all : 1u; held <= all && !forearms.empty(); ++held) {
      std::vector<Subtask> variant = s;
      for (std::size_t f = 0; f < forearms.size(); ++f)
        if (held & (1u << f)) variant[forearms[f]].assistance = Assistance::HoldOut;
      add(variant);
    }
  }
  return out;
}

/// Why `sequence` is not a valid subtask sequence for the arms in `dress`, or "" if it is: it must
/// dress every arm in `dress` exactly once, whole or as its forearm then its upper arm, and no
/// other arm.
inline std::string subtask_sequence_error(const std::vector<Subtask>& sequence, const std::vector<Side>& dress) {
  for (Side side : {Side::Left, Side::Right}) {
    int whole = 0, forearm = -1, upper = -1, count = 0;
    for (std::size_t k = 0; k < sequence.size(); ++k) {
      if (sequence[k].side != side) continue;
      ++count;
      if (sequence[k].kind == SubtaskKind::WholeArm) ++whole;
      if (sequence[k].kind == SubtaskKind::Forearm) forearm = int(k);
      if (sequence[k].kind == SubtaskKind::UpperArm) upper = int(k);
    }
    const bool dressed = std::find(dress.begin(), dress.end(), side) != dress.end();
    const std::string arm = to_string(side);
    if (!dressed && count > 0) return "dresses the " + arm + " arm, which 'dress' does not list";
    if (!dressed) continue;
    const bool split = whole == 0 && forearm >= 0 && upper >= 0 && count == 2;
    if (!(whole == 1 && count == 1) && !split)
      return "must dress the " + arm + " arm exactly once: " + arm + "_all, or " + arm + "_forearm then " + arm +
             "_upper_arm";
    if (split && upper < forearm) return arm + "_upper_arm comes before " + arm + "_forearm";
  }
  return "";
}

/// The built-in profile: the 50th-percentile model with the authors' forearm window (±30° of
/// horizontal) on both arms, dressing left then right — the same as
/// examples/data/profiles/50th-percentile.json.
inline Profile default_profile() {
  Profile p;
  p.name = "50th-percentile";
  p.left_rom.forearm_elevation_tolerance_rad = 30 * kPi / 180;
  p.right_rom.forearm_elevation_tolerance_rad = 30 * kPi / 180;
  p.subtask_sequences = default_subtask_sequences(p.dress);
  return p;
}

}  // namespace toorad
