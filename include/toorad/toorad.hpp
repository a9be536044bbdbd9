#pragma once
/// @file
/// toorad umbrella header: includes every module.
///
/// toorad plans robot-assisted dressing after TOORAD (Kapusta et al., "Personalized collaborative
/// plans for robot-assisted dressing via optimization and simulation", Autonomous Robots 2019).

#include "toorad/body.hpp"
#include "toorad/cloth.hpp"
#include "toorad/control.hpp"
#include "toorad/core.hpp"
#include "toorad/dexterity.hpp"
#include "toorad/dressing.hpp"
#include "toorad/geometry.hpp"
#include "toorad/ik_graph.hpp"
#include "toorad/io.hpp"
#include "toorad/neighbors.hpp"
#include "toorad/optim.hpp"
#include "toorad/robot.hpp"
#include "toorad/viz.hpp"
