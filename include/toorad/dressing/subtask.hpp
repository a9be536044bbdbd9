#pragma once
/// @file
/// Dressing subtasks: which arm, and which part of it one pull of the sleeve covers.

#include <string>

#include "toorad/body/human_model.hpp"

namespace toorad {

/// The part of an arm a subtask pulls the sleeve over.
enum class SubtaskKind { WholeArm, Forearm, UpperArm };

/// "all", "forearm" or "upper_arm" (the profile's spelling).
constexpr const char* to_string(SubtaskKind kind) noexcept {
  return kind == SubtaskKind::WholeArm ? "all" : kind == SubtaskKind::Forearm ? "forearm" : "upper_arm";
}

/// One dressing subtask: a side and a part ("left_all", "right_forearm", "left_upper_arm").
struct Subtask {
  Side side = Side::Left;
  SubtaskKind kind = SubtaskKind::WholeArm;
  bool operator==(const Subtask& o) const noexcept { return side == o.side && kind == o.kind; }
  bool operator!=(const Subtask& o) const noexcept { return !(*this == o); }
};

/// "left_all", "right_forearm", … (the profile's spelling).
inline std::string to_string(const Subtask& s) { return std::string(to_string(s.side)) + "_" + to_string(s.kind); }

}  // namespace toorad
