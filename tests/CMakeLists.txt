find_package(GTest REQUIRED)
include(GoogleTest)

set(TESTBED_TEST_BATCH 0 CACHE STRING "test files compiled together (0: a suite at once)")
# the allocation counter replaces malloc: a file of its own
set_source_files_properties(support/allocations.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# testbed_add_test(NAME LABEL SOURCES... [LIBS ...])
function(testbed_add_test name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} test_support nlohmann_json::nlohmann_json
                        GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # the tests' own code unoptimized: it checks, and the code it checks (the layers, the testbed
  # binary) is built as it is built. A test file compiles in three quarters of its time at -O3
  # (four fifths of it at -O1 under the sanitizers); the suites run as fast but for the unit
  # tests' own Eigen (3 s more in the Release suite, 9 s under the sanitizers)
  target_compile_options(${name} PRIVATE -O0)
  # the test files of a suite compiled together (each file's helpers in a namespace of its
  # name): gtest's and Eigen's templates are instantiated once a batch, not once a file
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${TESTBED_TEST_BATCH})
  # (under the sanitizers, their options are built in: tests/sanitizer/defaults.cpp)
  testbed_sanitizer_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# the references the tests compare with (Eigen's decompositions), compiled once for every suite,
# and where the checkout and the testbed binary are (in a source of their own: the test files
# compile the same in any clone)
add_library(test_support STATIC support/linear_algebra.cpp support/source_paths.cpp)
set_source_files_properties(support/source_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TESTBED_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";TESTBED_BINARY=\"$<TARGET_FILE:testbed>\"")
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC Eigen3::Eigen)
target_compile_options(test_support PRIVATE -O0)

testbed_add_test(controller_tests unit
  unit/damped_least_squares_test.cpp
  unit/task_priority_test.cpp
  unit/box_projection_test.cpp
  unit/joint_limits_test.cpp
  unit/rigid_body_test.cpp
  unit/viscoelastic_laws_test.cpp
  unit/law_closed_form_test.cpp
  unit/momentum_observer_test.cpp
  unit/observer_at_speed_test.cpp
  unit/circle_trajectory_test.cpp
  unit/controller_test.cpp
  support/allocations.cpp
  LIBS controller)

testbed_add_test(sim_tests unit
  unit/model_vs_mujoco_test.cpp
  unit/damage_test.cpp
  unit/scenario_test.cpp
  unit/trace_test.cpp
  unit/figures_test.cpp
  LIBS app)

testbed_add_test(case_tests integration
  integration/case_test.cpp
  integration/render_test.cpp
  integration/bad_input_test.cpp
  integration/robots_test.cpp
  integration/robot_interface_test.cpp
  integration/hand_test.cpp
  integration/output_keys_test.cpp
  integration/readme_test.cpp
  support/allocations.cpp
  LIBS app PNG::PNG)
add_dependencies(case_tests testbed)

testbed_add_test(regression_tests regression
  regression/batch_runs_test.cpp
  regression/case_figures_test.cpp
  regression/gate_test.cpp
  regression/golden_test.cpp
  regression/resume_test.cpp
  regression/slurm_test.cpp
  LIBS app)
add_dependencies(regression_tests testbed)

# the report's plots (tools/figures.py) on synthetic results with known answers, with Debian's
# interpreter (where python3-matplotlib is installed), as `testbed report` runs them
if(EXISTS /usr/bin/python3)
  set(TESTBED_PYTHON /usr/bin/python3)
else()
  set(TESTBED_PYTHON python3)
endif()
add_test(NAME Figures.ThePlotsShowWhatTheyClaim
         COMMAND ${TESTBED_PYTHON} -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/figures/figures_test.py)
set_tests_properties(Figures.ThePlotsShowWhatTheyClaim PROPERTIES LABELS unit)

# a fresh clone of a commit built before compiles from the compiler cache: no compile but the
# checkout's paths names the checkout (compile_commands.json, every object file)
# (under the sanitizers the commands alone: see the script)
set(objects "")
if(TESTBED_SANITIZE)
  set(objects --commands-only)
endif()
add_test(NAME Build.NoCompileButTheSourcePathsNamesTheCheckout
         COMMAND ${TESTBED_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/build/clone_independence_test.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${objects})
set_tests_properties(Build.NoCompileButTheSourcePathsNamesTheCheckout PROPERTIES LABELS unit)

# the mutation check's list stays applicable as the code changes: each mutant's text is in its
# file exactly once (tools/mutants.sh runs the mutants themselves; it is too long for CI)
add_test(NAME Mutants.EachMutantsTextIsInItsFileOnce
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/mutants.sh --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Mutants.EachMutantsTextIsInItsFileOnce PROPERTIES LABELS unit)
