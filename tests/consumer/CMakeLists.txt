# A separate project that uses an installed toorad exactly as a user would.
cmake_minimum_required(VERSION 3.25)
project(toorad_consumer LANGUAGES CXX)
find_package(toorad ${TOORAD_EXPECTED_VERSION} EXACT CONFIG REQUIRED)

# The target must come from the install tree, not from the source tree.
get_target_property(include_dirs toorad::toorad INTERFACE_INCLUDE_DIRECTORIES)
if(NOT include_dirs OR include_dirs STREQUAL "${TOORAD_SOURCE_DIR}/include")
  message(FATAL_ERROR "toorad::toorad include directories '${include_dirs}' are not in the install tree")
endif()

add_executable(toorad_consumer main.cpp)
target_compile_features(toorad_consumer PRIVATE cxx_std_17)
target_link_libraries(toorad_consumer PRIVATE toorad::toorad)

# The URDF part, when the package has it: linking toorad::urdf must bring liburdfdom and assimp.
if(TARGET toorad::urdf)
  target_link_libraries(toorad_consumer PRIVATE toorad::urdf)
  target_compile_definitions(toorad_consumer PRIVATE TOORAD_CONSUMER_URDF)
endif()
