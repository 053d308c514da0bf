# Hand-coded baseline actuator (MODEL.md 1-2 as one right-hand side on CVODE):
# independent of the block framework, to cross-check it and to benchmark against.
add_library(blocksim_baseline STATIC baseline_actuator.cpp)
add_library(blocksim::baseline ALIAS blocksim_baseline)
target_include_directories(blocksim_baseline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_baseline
  PUBLIC SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
         SUNDIALS::sunlinsoldense_shared
  PRIVATE blocksim::warnings)

# The benchmark programs: off in the sanitizer build (tools/sanitizer-build), where
# they would only add compile time to CI (the baseline above stays: tests use it).
option(BLOCKSIM_BENCHMARKS "build the benchmark programs of tools/bench" ON)
if(NOT BLOCKSIM_BENCHMARKS)
  return()
endif()

# The command line the benchmarks share (CLI11, as blocksim's).
add_library(blocksim_bench_options STATIC bench_options.cpp)
target_include_directories(blocksim_bench_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_bench_options PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE blocksim::io blocksim::warnings)

# Benchmarks (not CTest tests): diagram against baseline solve times, and the
# reproduce-paper study serial against two threads. Diagrams from the source tree.
add_executable(bench_actuator bench_actuator.cpp callgrind_profile.cpp)
target_link_libraries(bench_actuator PRIVATE blocksim::all blocksim::baseline blocksim_bench_options
                      nlohmann_json::nlohmann_json blocksim::warnings)
add_executable(bench_paper bench_paper.cpp)
target_link_libraries(bench_paper PRIVATE blocksim::all blocksim::paper blocksim_bench_options
                      nlohmann_json::nlohmann_json blocksim::warnings Threads::Threads)
foreach(bench bench_actuator bench_paper)
  target_compile_definitions(${bench} PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams")
endforeach()

# Scaling with diagram size: N cascade-controlled actuators, and a 100,000-block compile.
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE blocksim::all blocksim_bench_options blocksim::warnings)
target_compile_definitions(bench_scaling PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams")

# Sweep throughput with one and two threads, and the cost of a run's setup (reload
# against a DiagramTemplate's reuse).
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE blocksim::all blocksim_bench_options blocksim::warnings Threads::Threads)
target_compile_definitions(bench_sweep PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams")

# Rank 0's capacity as an MPI coordinator (docs/cluster.md's scaling model); run it
# under mpirun. bench_mpi.sh adds the sweep throughput with one and two ranks.
add_executable(bench_mpi bench_mpi.cpp)
target_link_libraries(bench_mpi PRIVATE blocksim::cluster blocksim::warnings)
