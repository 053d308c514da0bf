add_subdirectory(paper)
add_subdirectory(bench)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(blocksim ${cli_sources})
target_link_libraries(blocksim PRIVATE blocksim::all blocksim::paper blocksim::version CLI11::CLI11
                      nlohmann_json::nlohmann_json blocksim::warnings Threads::Threads)
# Where `reproduce-paper` finds the shipped diagrams unless told otherwise.
target_compile_definitions(blocksim PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams")
