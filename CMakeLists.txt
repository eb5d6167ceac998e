cmake_minimum_required(VERSION 3.22)
project(iiwa_compliance_testbed VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TESTBED_BUILD_TESTS "Build the tests" ON)
option(TESTBED_STRICT_WARNINGS "Treat warnings as errors" OFF)
option(TESTBED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESTBED_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(TESTBED_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TESTBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

set(TESTBED_WARNINGS -Wall -Wextra -Wpedantic)
if(TESTBED_STRICT_WARNINGS)
  list(APPEND TESTBED_WARNINGS -Werror)
endif()

# the controller core: Eigen and urdfdom only, never MuJoCo
add_library(controller
  controller/box_projection.cpp
  controller/circle_trajectory.cpp
  controller/controller.cpp
  controller/damped_least_squares.cpp
  controller/momentum_observer.cpp
  controller/rigid_body.cpp
  controller/robot_model.cpp
  controller/saturation.cpp
  controller/task_priority.cpp
  controller/viscoelastic_laws.cpp)
add_library(testbed::controller ALIAS controller)
target_include_directories(controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(controller PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM)
target_compile_options(controller PRIVATE ${TESTBED_WARNINGS})

# the simulation: MuJoCo scene, emulated robot interface, pushes, scenarios, runs and results
add_library(sim
  sim/batch.cpp
  sim/regression.cpp
  sim/image.cpp
  sim/renderer.cpp
  sim/report.cpp
  sim/results.cpp
  sim/robot_interface.cpp
  sim/run.cpp
  sim/scenario.cpp
  sim/scene.cpp
  sim/statistics.cpp
  sim/whiteboard.cpp)
add_library(testbed::sim ALIAS sim)
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim PUBLIC controller mujoco::mujoco yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})
# OSMesa is loaded at run time, only by a run that renders (sim/renderer.cpp): its header here
target_include_directories(sim PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(sim PUBLIC TESTBED_VERSION="${PROJECT_VERSION}"
  PRIVATE TESTBED_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
target_compile_options(sim PRIVATE ${TESTBED_WARNINGS})

add_executable(testbed sim/main.cpp)
target_link_libraries(testbed PRIVATE sim CLI11::CLI11)
target_compile_options(testbed PRIVATE ${TESTBED_WARNINGS})

if(TESTBED_FUZZ)
  add_executable(scenario_fuzzer tests/fuzz/scenario_fuzzer.cpp)
  target_link_libraries(scenario_fuzzer PRIVATE sim)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(scenario_fuzzer PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

option(TESTBED_BUILD_BENCHMARKS "Build the benchmarks (needs libbenchmark-dev, liborocos-kdl-dev)" OFF)
if(TESTBED_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(TESTBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
