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
  # line tables only (-g1): the reports keep their functions, files and lines. GCC at -O1 (half
  # the build time of -O2 -g); clang at -O2, which it compiles in the time of its -O1 and which
  # runs the sanitized suite about a tenth sooner
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(TESTBED_SANITIZE_OPTIMIZE -O2)
  else()
    set(TESTBED_SANITIZE_OPTIMIZE -O1)
  endif()
  add_compile_options(${TESTBED_SANITIZE_OPTIMIZE} -g1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# the sanitizers' options and LeakSanitizer's suppressions, built into each program of a
# sanitized build (tests/sanitizer/defaults.cpp)
if(TESTBED_SANITIZE OR TESTBED_FUZZ)
  add_library(sanitizer_defaults OBJECT tests/sanitizer/defaults.cpp)
endif()
function(testbed_sanitizer_defaults target)
  if(TARGET sanitizer_defaults)
    target_link_libraries(${target} PRIVATE sanitizer_defaults)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# A compiler cache (ccache, where installed; tools/setup.sh installs it). Paths below the checkout
# are hashed relative to it and the build directory not at all, and sources, debug information
# and __FILE__ name files relative to the checkout: a fresh clone of a commit built before finds
# its objects in the cache, and a change recompiles only the units it touches.
option(TESTBED_COMPILER_CACHE "Compile through ccache where it is installed" ON)
if(TESTBED_COMPILER_CACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(TESTBED_CCACHE ccache)
  if(TESTBED_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
        CCACHE_NOHASHDIR=true ${TESTBED_CCACHE})
  endif()
endif()
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
# every executable names its build (sim/files/build_id.h), whatever the toolchain's default
add_link_options("LINKER:--build-id=sha1")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # read by a test (and by editors)

set(TESTBED_WARNINGS -Wall -Wextra -Wpedantic)
if(TESTBED_STRICT_WARNINGS)
  list(APPEND TESTBED_WARNINGS -Werror)
endif()

# One target per layer; each sees only the layers below it (README, "Layout").
# testbed_layer(NAME SOURCES... LINKS ...): a static library of the layer, warnings on
function(testbed_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} ${ARG_LINKS})
  target_compile_options(${name} PRIVATE ${TESTBED_WARNINGS})
  # a layer's sources compiled together (in batches of 8): each parses Eigen and its other headers
  # and instantiates their templates once, not once a file
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
endfunction()

# controller/: the controller core, a pure library: Eigen and urdfdom only, never MuJoCo
testbed_layer(controller
  SOURCES controller/box_projection.cpp controller/circle_trajectory.cpp controller/controller.cpp
    controller/damped_least_squares.cpp controller/joint_limits.cpp controller/lemniscate_trajectory.cpp
    controller/momentum_observer.cpp controller/reference.cpp controller/rigid_body.cpp
    controller/robot_model.cpp controller/saturation.cpp controller/task_priority.cpp controller/tasks.cpp
    controller/viscoelastic_laws.cpp
  LINKS PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM)

# sim/plant/: the simulated robot in MuJoCo, from its own URDF; it shares with the controller only
# the interface's data (controller/robot_interface.h) and ParameterError, both header-only
testbed_layer(plant
  SOURCES sim/plant/board_contact.cpp sim/plant/hands.cpp sim/plant/plant_model.cpp sim/plant/pushes.cpp sim/plant/scene.cpp
    sim/plant/soft_contact.cpp
    sim/plant/simulated_robot.cpp
  LINKS PUBLIC Eigen3::Eigen mujoco::mujoco PRIVATE PkgConfig::URDFDOM)

# sim/files/: outputs written whole (staged beside their place, renamed into it), for the layers
# that write them, a file's content by a short name (its digest), and which build is running
testbed_layer(files SOURCES sim/files/atomic.cpp sim/files/build_id.cpp sim/files/digest.cpp)

# sim/render/: frames (OSMesa, loaded at run time by a run that renders), ink, whiteboards, PNG
testbed_layer(render
  SOURCES sim/render/damage.cpp sim/render/gl_clip.cpp sim/render/image.cpp sim/render/ink.cpp
    sim/render/offscreen.cpp sim/render/renderer.cpp sim/render/video.cpp sim/render/whiteboard.cpp
  LINKS PUBLIC plant PRIVATE files nlohmann_json::nlohmann_json PNG::PNG PkgConfig::LIBDEFLATE
    Threads::Threads
    ${CMAKE_DL_LIBS})
target_include_directories(render PRIVATE ${OSMESA_INCLUDE_DIRS})
# MuJoCo looks OSMesa's GL functions up through the executable's own OSMesaGetProcAddress
# (sim/render/gl_clip.h): every program that renders exports it
target_link_options(render INTERFACE "LINKER:--export-dynamic-symbol=OSMesaGetProcAddress")

# sim/experiment/: scenarios, rollouts, figures, the results layout
testbed_layer(experiment
  SOURCES sim/experiment/figures.cpp sim/experiment/results.cpp sim/experiment/rollout.cpp
    sim/experiment/hold_prediction.cpp sim/experiment/output_keys.cpp sim/experiment/profile.cpp sim/experiment/run.cpp sim/experiment/run_summary.cpp
    sim/experiment/scenario_reader.cpp
    sim/experiment/trace.cpp sim/experiment/yaml_reader.cpp
  LINKS PUBLIC controller plant render files yaml-cpp PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(experiment PUBLIC TESTBED_VERSION="${PROJECT_VERSION}"
  # a summary.json's bad value named by its place in the file (/pushes/0/start_s); nlohmann's
  # ABI tag keeps such values apart from those of the code built without it
  PRIVATE JSON_DIAGNOSTICS=1)

# sim/app/: the testbed command, batches, the regression gate, the report
testbed_layer(app
  SOURCES sim/app/batch.cpp sim/app/gate.cpp sim/app/report.cpp sim/app/run_command.cpp sim/app/set_up.cpp
    sim/app/source_paths.cpp sim/app/sweep.cpp sim/app/tables.cpp
  LINKS PUBLIC experiment)
# the checkout's paths in a source of their own, outside the unity sources: every other compile is
# the same in any clone of the same commit (a compiler cache serves them)
set_source_files_properties(sim/app/source_paths.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS "TESTBED_TOOLS_DIR=\"${PROJECT_SOURCE_DIR}/tools\";TESTBED_REPORT_TEMPLATE=\"${PROJECT_SOURCE_DIR}/sim/app/report_template.yaml\";TESTBED_SCENARIOS_DIR=\"${PROJECT_SOURCE_DIR}/scenarios\"")

add_executable(testbed sim/app/main.cpp)
target_link_libraries(testbed PRIVATE app CLI11::CLI11)
testbed_sanitizer_defaults(testbed)
target_compile_options(testbed PRIVATE ${TESTBED_WARNINGS})

if(TESTBED_FUZZ)
  # the untrusted inputs: scenarios, URDFs, --set / --sweep values and sweep files
  foreach(target scenario_fuzzer urdf_fuzzer set_fuzzer)
    add_executable(${target} tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE app)
    testbed_sanitizer_defaults(${target})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

option(TESTBED_BUILD_BENCHMARKS "Build the benchmarks (needs libbenchmark-dev, liborocos-kdl-dev)" OFF)
if(TESTBED_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(TESTBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
