#pragma once
/// @file
/// Dressing subtasks: which arm, and which part of it one pull of the sleeve covers.

#include <optional>
#include <string>
#include <string_view>

#include "toorad/body/human_model.hpp"

namespace toorad {

/// The part of an arm a subtask pulls the sleeve over.
enum class SubtaskKind { WholeArm, Forearm, UpperArm };

/// "all", "forearm" or "upper_arm" (the profile's spelling).
constexpr const char* to_string(SubtaskKind kind) noexcept {
  return kind == SubtaskKind::WholeArm ? "all" : kind == SubtaskKind::Forearm ? "forearm" : "upper_arm";
}

/// The kind named "all", "forearm" or "upper_arm"; nullopt for any other text.
constexpr std::optional<SubtaskKind> parse_subtask_kind(std::string_view name) noexcept {
  for (SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm})
    if (name == to_string(kind)) return kind;
  return std::nullopt;
}

/// How a subtask's sleeve goes on: the robot pulls it along the still arm (TOORAD's way), or the
/// robot holds it still and the person puts the arm through it (dressing/held_sleeve.hpp; the
/// forearm only).
enum class Assistance { Pull, HoldOut };

/// "pull" or "hold_out" (the files' spelling).
constexpr const char* to_string(Assistance a) noexcept { return a == Assistance::Pull ? "pull" : "hold_out"; }

/// The assistance named "pull" or "hold_out"; nullopt for any other text.
constexpr std::optional<Assistance> parse_assistance(std::string_view name) noexcept {
  for (Assistance a : {Assistance::Pull, Assistance::HoldOut})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

/// One dressing subtask: a side, a part and how its sleeve goes on ("left_all", "right_forearm",
/// "left_upper_arm", "left_forearm_held" — the forearm through a sleeve the robot holds).
struct Subtask {
  Side side = Side::Left;
  SubtaskKind kind = SubtaskKind::WholeArm;
  Assistance assistance = Assistance::Pull;  ///< HoldOut only with the forearm
  bool operator==(const Subtask& o) const noexcept {
    return side == o.side && kind == o.kind && assistance == o.assistance;
  }
  bool operator!=(const Subtask& o) const noexcept { return !(*this == o); }
};

/// The suffix of a held subtask's name.
inline constexpr std::string_view kHeldSuffix = "_held";

/// "left_all", "right_forearm", "left_forearm_held", … (the profile's spelling).
inline std::string to_string(const Subtask& s) {
  return std::string(to_string(s.side)) + "_" + to_string(s.kind) +
         (s.assistance == Assistance::HoldOut ? std::string(kHeldSuffix) : std::string());
}

/// The subtask named "<left|right>_<all|forearm|upper_arm>" or "<left|right>_forearm_held";
/// nullopt for any other text.
constexpr std::optional<Subtask> parse_subtask(std::string_view name) noexcept {
  Assistance assistance = Assistance::Pull;
  if (name.size() > kHeldSuffix.size() && name.substr(name.size() - kHeldSuffix.size()) == kHeldSuffix) {
    assistance = Assistance::HoldOut;
    name = name.substr(0, name.size() - kHeldSuffix.size());
  }
  const std::size_t underscore = name.find('_');
  if (underscore == std::string_view::npos) return std::nullopt;
  const std::optional<Side> side = parse_side(name.substr(0, underscore));
  const std::optional<SubtaskKind> kind = parse_subtask_kind(name.substr(underscore + 1));
  if (!side || !kind) return std::nullopt;
  if (assistance == Assistance::HoldOut && *kind != SubtaskKind::Forearm) return std::nullopt;
  return Subtask{*side, *kind, assistance};
}

}  // namespace toorad
