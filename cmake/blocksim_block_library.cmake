# blocksim_add_block_library(NAME SOURCES file.cpp... [OUTPUT_DIRECTORY dir])
#
# Builds a block library that `blocksim` loads at run time (--plugin FILE,
# BLOCKSIM_PLUGIN_PATH, or <plugin file="..."/> in a diagram): the shared module
# libNAME.so. Its blocks are written as built-in ones (BLOCKSIM_REGISTER_BLOCK in
# their .cpp). Shipped with the installed package (find_package(blocksim)) and used
# in the source tree by the plugin tests.
#
# What it adds to the sources: cmake/blocksim_plugin_entry.cpp, compiled here with
# BLOCKSIM_PLUGIN defined, so that
#  - the library carries this compiler's and this blocksim's ABI tag
#    (framework/plugin_abi.h), which blocksim compares with its own before using the
#    library, and
#  - the blocks' static registrations wait in the library's own list until blocksim
#    has checked that tag and asks for them (framework/plugin.h): a library built for
#    another blocksim registers nothing.
function(blocksim_add_block_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "OUTPUT_DIRECTORY" "SOURCES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "blocksim_add_block_library(${name}): no SOURCES given")
  endif()
  add_library(${name} MODULE ${arg_SOURCES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/blocksim_plugin_entry.cpp)
  target_link_libraries(${name} PRIVATE blocksim::framework)
  if(TARGET blocksim::version)  # blocksim's own build tree: the generated version.h
    target_link_libraries(${name} PRIVATE blocksim::version)
  endif()
  target_compile_definitions(${name} PRIVATE BLOCKSIM_PLUGIN)
  # An unresolved symbol is a link error here rather than a load error in blocksim.
  target_link_options(${name} PRIVATE LINKER:--no-undefined)
  if(arg_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${arg_OUTPUT_DIRECTORY})
  endif()
endfunction()
