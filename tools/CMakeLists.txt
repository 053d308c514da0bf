file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_sources)
  add_executable(blocksim ${cli_sources})
  target_link_libraries(blocksim PRIVATE blocksim::all CLI11::CLI11 nlohmann_json::nlohmann_json
                        blocksim::warnings Threads::Threads)
endif()
add_subdirectory(bench)
