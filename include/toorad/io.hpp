#pragma once
/// @file
/// Module umbrella: file formats (profiles, plans, fault files, execution reports, feasibility
/// datasets) and the one JSON reader they share.

#include "toorad/io/execution_json.hpp"
#include "toorad/io/feasibility_dataset.hpp"
#include "toorad/io/garment_json.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/io/personal_sleeve_maps.hpp"
#include "toorad/io/plan_json.hpp"
#include "toorad/io/profile_json.hpp"
#include "toorad/io/sleeve_maps.hpp"
