add_subdirectory(paper)
add_subdirectory(bench)

# The run summary of the commands (cli/run_support.h), which `serve` shares: a static
# library of its own (position independent) so that the module "serve" links it too.
add_library(blocksim_run_support STATIC cli/run_support.cpp)
set_target_properties(blocksim_run_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(blocksim_run_support PUBLIC blocksim::all nlohmann_json::nlohmann_json PRIVATE blocksim::warnings)

# `blocksim serve`'s editor back end (tools/serve/): its edits, views and runs in a
# static library the tests link; its HTTP server (cpp-httplib) in the module "serve"
# (serve/serve_module.h), which only `serve` loads.
file(GLOB serve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.cpp)
list(FILTER serve_sources EXCLUDE REGEX "/(editor_server|serve_module)\\.cpp$")
add_library(blocksim_serve_core STATIC ${serve_sources})
set_target_properties(blocksim_serve_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(blocksim_serve_core PUBLIC blocksim::all blocksim_run_support nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE tinyxml2::tinyxml2 blocksim::warnings)
blocksim_module(serve serve/editor_server.cpp serve/serve_module.cpp
                LINK blocksim_serve_core PkgConfig::HTTPLIB tinyxml2::tinyxml2)

# The commands as a library (everything but main), so that the fuzz target of the
# option parser and the tests parse options exactly as `blocksim` does.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/(main|run_support)\\.cpp$")
add_library(blocksim_cli STATIC ${cli_sources})
add_library(blocksim::cli ALIAS blocksim_cli)
blocksim_unity_batches(blocksim_cli)  # CLI11 and cpp-httplib are parsed once per batch
target_link_libraries(blocksim_cli PUBLIC blocksim::all blocksim::paper blocksim::version CLI11::CLI11
                      nlohmann_json::nlohmann_json Threads::Threads blocksim_run_support blocksim_serve_core
                      PRIVATE tinyxml2::tinyxml2 blocksim::warnings)
# Where `reproduce-paper` finds the shipped diagrams and `serve` the built editor
# unless installed (cli/installed_paths.h).
target_compile_definitions(blocksim_cli PRIVATE BLOCKSIM_DIAGRAM_DIR="${PROJECT_SOURCE_DIR}/diagrams"
                           BLOCKSIM_EDITOR_ASSET_DIR="${PROJECT_BINARY_DIR}/web/editor/dist")

add_executable(blocksim cli/main.cpp)
target_link_libraries(blocksim PRIVATE blocksim::cli blocksim::warnings)
# The back-ends it loads when a command or a file format needs them (framework/module.h).
add_dependencies(blocksim blocksim_modules)
# The dynamic loader looks every symbol up in the process's libraries in the order the
# program lists them (then their own, breadth first), so the libraries most lookups
# end in come first: libstdc++, libm, libc, and SUNDIALS' serial vector and CVODE,
# which the other SUNDIALS libraries call through (BIND_NOW: all at start). Measured:
# 9.2 to 6.7 M instructions of dynamic loading at each start (docs/performance.md,
# third pass). The libraries are the same; only their order in the program differs.
target_link_options(blocksim PRIVATE LINKER:--push-state,--no-as-needed -lstdc++ -l:libm.so.6 -l:libc.so.6
                    $<TARGET_LINKER_FILE:SUNDIALS::nvecserial_shared> $<TARGET_LINKER_FILE:SUNDIALS::cvode_shared>
                    LINKER:--pop-state)
