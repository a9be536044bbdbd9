#pragma once
/// @file
/// Module umbrella: the layered graph of IK solutions and its exact best path.

#include "toorad/ik_graph/layered_graph.hpp"
