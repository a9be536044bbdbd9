#pragma once
/// @file
/// Module umbrella: segments, tapered capsules, boxes, cylinders and their distances; FCL objects of them.

#include "toorad/geometry/axis_frame.hpp"
#include "toorad/geometry/box.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/capsule_convex_distance.hpp"
#include "toorad/geometry/collision_world.hpp"
#include "toorad/geometry/convex_distance.hpp"
#include "toorad/geometry/convex_line_search.hpp"
#include "toorad/geometry/cylinder.hpp"
#include "toorad/geometry/fcl_shapes.hpp"
#include "toorad/geometry/segment_distance.hpp"
#include "toorad/geometry/shape_set.hpp"
