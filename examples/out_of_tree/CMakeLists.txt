# An out-of-tree block library: a Backlash block built against an installed blocksim.
#   cmake -S examples/out_of_tree -B build-backlash -DCMAKE_PREFIX_PATH=<blocksim prefix>
#   cmake --build build-backlash && ctest --test-dir build-backlash
#   <prefix>/bin/blocksim run build-backlash/backlash_demo.xml
cmake_minimum_required(VERSION 3.24)
project(backlash_blocks LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(blocksim 0.2 CONFIG REQUIRED)
find_package(GTest REQUIRED)

# libbacklash_blocks.so, and the diagram that loads it beside it.
blocksim_add_block_library(backlash_blocks SOURCES backlash.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
configure_file(backlash_demo.xml ${CMAKE_BINARY_DIR}/backlash_demo.xml COPYONLY)

# The block's unit test, through the installed BlockHarness and the real library.
enable_testing()
include(GoogleTest)
add_executable(backlash_test backlash_test.cpp)
target_link_libraries(backlash_test PRIVATE blocksim::testing GTest::gtest_main)
target_compile_definitions(backlash_test PRIVATE BACKLASH_LIBRARY="$<TARGET_FILE:backlash_blocks>")
add_dependencies(backlash_test backlash_blocks)
gtest_discover_tests(backlash_test)

# A program that runs the diagram through the embedding API.
add_executable(run_backlash run_backlash.cpp)
# The engine and the built-in blocks (Sine drives the backlash).
target_link_libraries(run_backlash PRIVATE blocksim::framework blocksim::blocks)
add_test(NAME RunBacklashDemo COMMAND run_backlash ${CMAKE_BINARY_DIR}/backlash_demo.xml)
