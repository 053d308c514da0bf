file(GLOB framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blocksim_framework STATIC ${framework_sources})
add_library(blocksim::framework ALIAS blocksim_framework)
target_include_directories(blocksim_framework PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_framework
  PUBLIC Eigen3::Eigen
  PRIVATE blocksim::warnings Boost::graph tinyxml2::tinyxml2 PkgConfig::MUPARSER
          SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared nlohmann_json::nlohmann_json Threads::Threads NLopt::nlopt)

# The band and sparse (KLU, from libsuitesparse-dev) linear solvers of cvode_solver.cpp.
target_link_libraries(blocksim_framework
  PRIVATE SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
          SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared)

# IDA for diagrams with algebraic loops (ida_solver.cpp).
target_link_libraries(blocksim_framework PRIVATE SUNDIALS::ida_shared)

# Test support: runs one block alone (framework/testing/).
add_library(blocksim_testing STATIC testing/block_harness.cpp testing/partials_check.cpp)
add_library(blocksim::testing ALIAS blocksim_testing)
target_link_libraries(blocksim_testing PUBLIC blocksim::framework PRIVATE blocksim::warnings)
