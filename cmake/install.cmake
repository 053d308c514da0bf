# `cmake --install build --prefix P`: the blocksim command, the shared libraries, the
# back-end modules (P/lib/blocksim/blocksim_*.so, installed by blocksim_module() in
# cmake/BlocksimLibraries.cmake; framework/module.h), the public headers (under P/include/blocksim, included as "framework/block.h"), the
# shipped diagrams and XML libraries (P/share/blocksim/diagrams) and the CMake package
# (P/lib/cmake/blocksim): find_package(blocksim 0.2 CONFIG REQUIRED) gives
# blocksim::framework, blocksim::blocks, blocksim::models, blocksim::testing (and each
# framework layer, blocksim::api ... blocksim::analysis, blocksim::embed,
# blocksim::cluster), the imported blocksim::blocksim command and
# blocksim_add_block_library. docs/extending.md is the user's side.
include(CMakePackageConfigHelpers)

set(BLOCKSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/blocksim)
set(BLOCKSIM_DATA_DIR ${CMAKE_INSTALL_DATADIR}/blocksim)

install(TARGETS blocksim_api blocksim_model blocksim_solvers blocksim_jacobian blocksim_simulation
                blocksim_loader blocksim_io blocksim_studies blocksim_analysis blocksim_embed blocksim_cluster
                blocksim_framework
                blocksim_testing blocksim_blocks blocksim_models blocksim
        EXPORT blocksimTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
set_target_properties(blocksim PROPERTIES EXPORT_NAME blocksim)

foreach(tree framework blocks models)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${tree}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/blocksim/${tree}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/framework/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/blocksim/framework)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/diagrams DESTINATION ${BLOCKSIM_DATA_DIR})

install(EXPORT blocksimTargets NAMESPACE blocksim:: DESTINATION ${BLOCKSIM_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/blocksimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/blocksimConfig.cmake
  INSTALL_DESTINATION ${BLOCKSIM_CMAKE_DIR}
  PATH_VARS BLOCKSIM_DATA_DIR)
# SameMajorVersion: find_package(blocksim 0.2) accepts 0.2, 0.3, ... but not 1.x
# (docs/extending.md says why).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/blocksimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/blocksimConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/blocksimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/blocksim_block_library.cmake
              ${PROJECT_SOURCE_DIR}/cmake/blocksim_plugin_entry.cpp
        DESTINATION ${BLOCKSIM_CMAKE_DIR})

include(${PROJECT_SOURCE_DIR}/cmake/package.cmake)
