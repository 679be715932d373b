# Host reference models (double precision, Eigen): linear state-space models of
# ADRC, the PIDF equivalents and the plants, exact ZOH discretisation, closed
# loops, the gang of seven and time simulation with the tick semantics of
# tests/golden/README.md. Host only: never compiled for the targets.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)

add_library(adrc_sim STATIC
  src/state_space.cpp
  src/eigenvalues.cpp
  src/discretize.cpp
  src/controllers.cpp
  src/plants.cpp
  src/closed_loop.cpp
  src/simulate.cpp
  src/golden.cpp
  src/accuracy_map.cpp
  src/margins.cpp)
add_library(adrc::sim ALIAS adrc_sim)
target_compile_features(adrc_sim PUBLIC cxx_std_17)
target_include_directories(adrc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Eigen3::Eigen and nlohmann_json are imported targets: their include
# directories are passed as -isystem, so -Wconversion/-Wshadow inside them stay
# quiet while our own code keeps the strict warnings.
target_link_libraries(adrc_sim PUBLIC adrc::core Eigen3::Eigen nlohmann_json::nlohmann_json)
if(TARGET adrc_warnings)
  target_link_libraries(adrc_sim PRIVATE adrc_warnings)
endif()

# The experiments (programs whose output docs/ quotes) are not tests: the
# sanitizer preset leaves them out (ADRC_BUILD_EXPERIMENTS OFF) to save CI time.
option(ADRC_BUILD_EXPERIMENTS "Build the programs of sim/experiments" ON)
if(ADRC_BUILD_EXPERIMENTS)
  add_subdirectory(experiments)
endif()

# The command-line tools live in sim/tools/ (separate work); picked up when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()

# The accuracy map runs millions of ticks per point: optimised in every
# preset (the Debug build would take minutes; the arithmetic is the same).
set_source_files_properties(src/accuracy_map.cpp PROPERTIES COMPILE_OPTIONS "-O2")
# The margins scan thousands of frequencies per loop and take the closed
# loop's eigenvalues for every stability verdict: optimised as well.
set_source_files_properties(src/margins.cpp src/eigenvalues.cpp PROPERTIES COMPILE_OPTIONS "-O2")
