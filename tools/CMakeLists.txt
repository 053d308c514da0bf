add_subdirectory(paper)
add_subdirectory(bench)

# The commands as a library (everything but main), so that the fuzz target of the
# option parser and the tests parse options exactly as `blocksim` does.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/main\\.cpp$")
# `blocksim serve`'s server (tools/serve/): part of the commands, as it shares their
# run summary (cli/run_support.h).
file(GLOB serve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.cpp)
list(APPEND cli_sources ${serve_sources})
add_library(blocksim_cli STATIC ${cli_sources})
add_library(blocksim::cli ALIAS blocksim_cli)
blocksim_unity_batches(blocksim_cli)  # CLI11 and cpp-httplib are parsed once per batch
target_link_libraries(blocksim_cli PUBLIC blocksim::all blocksim::paper blocksim::version CLI11::CLI11
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE PkgConfig::HTTPLIB tinyxml2::tinyxml2 blocksim::warnings)
# Where `reproduce-paper` finds the shipped diagrams and `serve` the built editor
# unless installed (cli/installed_paths.h).
target_compile_definitions(blocksim_cli PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams"
                           BLOCKSIM_EDITOR_ASSET_DIR="${PROJECT_BINARY_DIR}/web/editor/dist")

add_executable(blocksim cli/main.cpp)
target_link_libraries(blocksim PRIVATE blocksim::cli blocksim::warnings)
