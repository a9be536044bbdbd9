#pragma once
/// @file
/// Module umbrella: execution — the ros2_control-shaped hardware interface, the robot's arm (the
/// PR2 or any robot file's), the mock robot with its capacitive and force-torque sensors, the
/// person's motion, faults, and the dressing executor.

#include "toorad/control/capacitive_sensor.hpp"
#include "toorad/control/chain_arm.hpp"
#include "toorad/control/dressing_run.hpp"
#include "toorad/control/executor.hpp"
#include "toorad/control/fault_plan.hpp"
#include "toorad/control/hardware_component.hpp"
#include "toorad/control/hardware_interface.hpp"
#include "toorad/control/mock_robot.hpp"
#include "toorad/control/mock_sleeve.hpp"
#include "toorad/control/person_motion.hpp"
#include "toorad/control/plan_execution.hpp"
#include "toorad/control/plan_validation.hpp"
#include "toorad/control/pr2_arm.hpp"
#include "toorad/control/robot_arm.hpp"
