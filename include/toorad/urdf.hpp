#pragma once
/// @file
/// Module umbrella: robots from URDF files (needs the CMake target toorad::urdf, liburdfdom). Not
/// part of toorad/toorad.hpp, so that the rest of the library does not depend on liburdfdom.

#include "toorad/urdf/urdf_chain.hpp"
