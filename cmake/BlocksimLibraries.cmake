# How blocksim builds its own shared libraries (not installed: the package's users
# get the targets, not these helpers).
#
# blocksim_shared_library(TARGET EXPORT_NAME): libblocksim_<x>.so.<major>.<minor>
# with that SONAME (0.x releases may change the ABI at every minor version), exported
# as blocksim::EXPORT_NAME, and linked with --no-undefined so a call into a layer the
# library does not link (a layering violation) fails at that library's link.
function(blocksim_shared_library target export_name)
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    EXPORT_NAME ${export_name})
  target_link_options(${target} PRIVATE LINKER:--no-undefined)
  # Calls inside the library need not go through the PLT, nor may a program replace
  # them: GCC can then inline across its functions as in a static build.
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  target_link_options(${target} PRIVATE LINKER:-Bsymbolic-functions)
endfunction()

# blocksim_block_anchor(TARGET ANCHOR): a built-in block library (blocks/, models/)
# registers its types from static initialisers, and a program need not call into it
# by name, so the linker (--as-needed, the default here) would drop it. It defines
# the C function ANCHOR (cmake/registration_anchor.cpp); whoever links the library
# compiles a reference to ANCHOR into one of its own
# objects (the library's INTERFACE_SOURCES, cmake/registration_anchor_ref.cpp.in):
# the linker then keeps the library as needed even under --as-needed (the default
# here), so its blocks are registered when the program starts.
# Not hidden visibility: the unit tests call block-internal functions (the pneumatic
# formulas, Fcn's name rules), and calls inside the library are bound there anyway
# (-Bsymbolic-functions above).
function(blocksim_block_anchor target anchor)
  target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/registration_anchor.cpp)
  target_compile_definitions(${target} PRIVATE BLOCKSIM_LIBRARY_ANCHOR=${anchor})
  set(LIBRARY ${target})
  set(ANCHOR ${anchor})
  set(reference ${PROJECT_BINARY_DIR}/generated/${anchor}_reference.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/registration_anchor_ref.cpp.in ${reference} @ONLY)
  target_sources(${target} INTERFACE $<BUILD_INTERFACE:${reference}>
                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_LIBDIR}/cmake/blocksim/${anchor}_reference.cpp>)
  install(FILES ${reference} DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
endfunction()

# blocksim_module(NAME SOURCES... [LINK libraries...]): an optional back-end
# (framework/module.h): the shared module blocksim_NAME.so in <libdir>/blocksim/ of
# the build tree and of the installation, loaded by load_module() when first used, so
# its libraries stay out of programs that never use it. Linked with --no-undefined
# like the layers; every blocksim program depends on the blocksim_modules target so
# that the modules are built whenever it is.
if(NOT TARGET blocksim_modules)
  add_custom_target(blocksim_modules)
endif()
function(blocksim_module name)
  cmake_parse_arguments(PARSE_ARGV 1 module "" "" "LINK")
  add_library(blocksim_${name}_module MODULE ${module_UNPARSED_ARGUMENTS})
  set_target_properties(blocksim_${name}_module PROPERTIES
    PREFIX "" OUTPUT_NAME blocksim_${name}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/blocksim
    INSTALL_RPATH "$ORIGIN/..")
  target_link_libraries(blocksim_${name}_module PRIVATE ${module_LINK} blocksim::version blocksim::warnings)
  target_link_options(blocksim_${name}_module PRIVATE LINKER:--no-undefined)
  add_dependencies(blocksim_modules blocksim_${name}_module)
  install(TARGETS blocksim_${name}_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/blocksim)
endfunction()
