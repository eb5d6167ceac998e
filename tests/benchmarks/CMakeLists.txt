# Benchmarks (Google Benchmark; KDL is the controller's peer): tools/bench.sh builds and runs them.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(controller_bench controller_bench.cpp)
target_link_libraries(controller_bench PRIVATE app benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_include_directories(controller_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE app benchmark::benchmark)

add_executable(batch_bench batch_bench.cpp)
target_link_libraries(batch_bench PRIVATE benchmark::benchmark)
target_compile_definitions(batch_bench PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(batch_bench testbed)

foreach(bench controller_bench render_bench batch_bench)
  target_compile_definitions(${bench} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${bench} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${bench} PRIVATE ${TESTBED_WARNINGS})
  set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
