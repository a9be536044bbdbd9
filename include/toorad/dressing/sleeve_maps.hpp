#pragma once
/// @file
/// A person's sleeve maps: per subtask kind, the fixed-radius classifier of the cloth trials'
/// outcomes over the arm configuration (docs/dressing.md, "Sleeve maps"). Loaded from files by
/// load_sleeve_maps (io/sleeve_maps.hpp).

#include <array>
#include <cstddef>
#include <memory>

#include "toorad/body/subtask.hpp"
#include "toorad/neighbors/radius_classifier.hpp"

namespace toorad {

/// One sleeve map: the outcome (int(SleeveOutcome)) of a sleeve trial predicted from its 4 arm
/// angles [rad].
using SleeveMap = RadiusNeighborsClassifier<double, 4>;

/// The sleeve maps of one person, one per subtask kind pulled and one for the forearm put through
/// a held sleeve, or none. A value: copies share the same immutable maps, which live as long as
/// any copy does.
class SleeveMaps {
 public:
  /// The map for `kind` put on with `assistance` (HoldOut: the forearm only; other kinds have
  /// none), or null when there is none (the planner then skips the map check).
  const SleeveMap* get(SubtaskKind kind, Assistance assistance = Assistance::Pull) const noexcept {
    if (assistance == Assistance::HoldOut) return kind == SubtaskKind::Forearm ? held_forearm_.get() : nullptr;
    return maps_[index(kind)].get();
  }
  /// Sets (or with null clears) the map for `kind` put on with `assistance` (HoldOut: the forearm's;
  /// ignored for another kind).
  void set(SubtaskKind kind, std::shared_ptr<const SleeveMap> map, Assistance assistance = Assistance::Pull) noexcept {
    if (assistance == Assistance::HoldOut) {
      if (kind == SubtaskKind::Forearm) held_forearm_ = std::move(map);
      return;
    }
    maps_[index(kind)] = std::move(map);
  }

 private:
  static std::size_t index(SubtaskKind kind) noexcept { return static_cast<std::size_t>(kind); }
  std::array<std::shared_ptr<const SleeveMap>, 3> maps_;
  std::shared_ptr<const SleeveMap> held_forearm_;
};

}  // namespace toorad
