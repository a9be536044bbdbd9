#pragma once
/// @file
/// Module umbrella: the personalized capsule body model, arm kinematics, range of motion,
/// self-collision, the shoulder-torque cost and the person's own reach.

#include "toorad/body/arm_angles.hpp"
#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/arm_reach.hpp"
#include "toorad/body/gravity_torque.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/measurements.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/self_collision.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
