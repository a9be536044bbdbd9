#pragma once
/// @file
/// Module umbrella: robots from URDF and robot files — chains, collision shapes, meshes. Needs the
/// CMake target toorad::urdf (liburdfdom, assimp); not part of toorad/toorad.hpp, so that the rest
/// of the library does not depend on them.

#include "toorad/urdf/robot_file.hpp"
#include "toorad/urdf/urdf_chain.hpp"
#include "toorad/urdf/urdf_collision.hpp"
