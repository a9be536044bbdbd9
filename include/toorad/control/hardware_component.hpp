#pragma once
/// @file
/// The lifecycle of one hardware component, owned once for every SystemInterface implementation
/// (as ros2_control's hardware_interface::System wraps a SystemInterface): the component moves
/// between the LifecycleStates, calls the implementation's callback for each transition, and
/// refuses read() and write() in the states that do not allow them. Implementations only do the
/// work of each transition.
///
/// Transitions: configure (Unconfigured → Inactive, on_configure), activate (Inactive → Active,
/// on_activate), deactivate (Active → Inactive, on_deactivate), cleanup (Inactive → Unconfigured,
/// on_cleanup), error (from Inactive or Active: on_error; Success → Unconfigured, anything else →
/// Finalized). A callback that fails leaves the state unchanged (error excepted); a transition
/// asked for in a state that does not have it fails without calling the implementation.

#include "toorad/control/hardware_interface.hpp"

namespace toorad {

/// One hardware component and its lifecycle state (see the file comment). Refers to the
/// implementation, which must outlive it.
class HardwareComponent {
 public:
  explicit HardwareComponent(SystemInterface& hardware) noexcept : hardware_(&hardware) {}

  LifecycleState state() const noexcept { return state_; }

  CallbackReturn configure() {
    return transition(LifecycleState::Unconfigured, LifecycleState::Inactive, &SystemInterface::on_configure);
  }
  CallbackReturn activate() {
    return transition(LifecycleState::Inactive, LifecycleState::Active, &SystemInterface::on_activate);
  }
  CallbackReturn deactivate() {
    return transition(LifecycleState::Active, LifecycleState::Inactive, &SystemInterface::on_deactivate);
  }
  CallbackReturn cleanup() {
    return transition(LifecycleState::Inactive, LifecycleState::Unconfigured, &SystemInterface::on_cleanup);
  }
  /// Handles an error reported by read() or write() (or seen by the caller).
  CallbackReturn error() {
    if (state_ != LifecycleState::Inactive && state_ != LifecycleState::Active) return CallbackReturn::Failure;
    const CallbackReturn r = hardware_->on_error();
    state_ = r == CallbackReturn::Success ? LifecycleState::Unconfigured : LifecycleState::Finalized;
    return r;
  }

  /// The implementation's read() when Inactive or Active; Error otherwise.
  /// Allocation: none (the implementation's contract). Complexity: the implementation's.
  ReturnType read(Time time, Duration period, State& out) noexcept {
    if (state_ != LifecycleState::Inactive && state_ != LifecycleState::Active) return ReturnType::Error;
    return hardware_->read(time, period, out);
  }
  /// The implementation's write() when Active; Error otherwise.
  /// Allocation: none (the implementation's contract). Complexity: the implementation's.
  ReturnType write(Time time, Duration period, const Command& command) noexcept {
    if (state_ != LifecycleState::Active) return ReturnType::Error;
    return hardware_->write(time, period, command);
  }

 private:
  CallbackReturn transition(LifecycleState from, LifecycleState to, CallbackReturn (SystemInterface::*callback)()) {
    if (state_ != from) return CallbackReturn::Failure;
    const CallbackReturn r = (hardware_->*callback)();
    if (r == CallbackReturn::Success) state_ = to;
    return r;
  }

  SystemInterface* hardware_;
  LifecycleState state_ = LifecycleState::Unconfigured;
};

}  // namespace toorad
