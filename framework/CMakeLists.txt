# The framework is one library per layer (framework/README.md). Each links only the
# layers below it, so an include that goes up the stack fails to link; the
# LayeringCheck test also rejects such an include where the linker would not see it.
#
#   api (this folder): the block-authoring API
#   model      -> api
#   solvers    -> api
#   jacobian   -> model, solvers
#   simulation -> model, jacobian, solvers
#   loader     -> model, simulation
#   io         -> simulation
#   studies    -> loader, io, simulation
#   analysis   -> studies (operating points, linearisation, frequency response)
#   embed      -> studies   (the embedding API, framework/embed/blocksim.h)
#   cluster    -> studies   (sweeps and tuning over MPI; Open MPI in the module "mpi" when it is there)
#
# blocksim_framework_layer(NAME DIR [PUBLIC deps...] [PRIVATE deps...]): every .cpp
# in DIR is compiled into the shared library blocksim_NAME (alias blocksim::NAME,
# installed as libblocksim_NAME.so, see cmake/BlocksimLibraries.cmake). Headers are
# included as "framework/..." from the source tree, or from <prefix>/include/blocksim
# once installed.
function(blocksim_framework_layer name dir)
  cmake_parse_arguments(PARSE_ARGV 2 layer "" "" "PUBLIC;PRIVATE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(blocksim_${name} SHARED ${sources})
  add_library(blocksim::${name} ALIAS blocksim_${name})
  blocksim_shared_library(blocksim_${name} ${name})
  target_include_directories(blocksim_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/blocksim>)
  target_link_libraries(blocksim_${name} PUBLIC ${layer_PUBLIC} PRIVATE blocksim::warnings ${layer_PRIVATE})
endfunction()

# framework/version.h, generated from project()'s version. Installed next to the other
# headers; in the build tree only what includes it sees the generated folder
# (blocksim::version), so the other targets' compile lines stay as they were.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/framework/version.h @ONLY)
add_library(blocksim_version INTERFACE)
add_library(blocksim::version ALIAS blocksim_version)
target_include_directories(blocksim_version INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# dl: block libraries (plugin.cpp) and back-end modules (module.cpp) loaded at run time.
blocksim_framework_layer(api .
  PRIVATE PkgConfig::MUPARSER ${CMAKE_DL_LIBS} blocksim::version)
blocksim_framework_layer(model model
  PUBLIC blocksim::api
  PRIVATE Boost::graph)
# CVODE (dense and band linear solvers; KLU, libsuitesparse-dev, in a module); public
# because the installed solvers/sundials_support.h includes SUNDIALS' headers.
blocksim_framework_layer(solvers solvers
  PUBLIC blocksim::api
         SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared)
# IDA (solvers/ida_solver.h) and KLU (solvers/klu_linear_solver.h) are modules, loaded
# for a model with algebraic loops and for a sparse linear solver.
blocksim_module(ida solvers/ida/ida_module.cpp LINK blocksim::solvers SUNDIALS::ida_shared)
blocksim_module(klu solvers/klu/klu_module.cpp LINK blocksim::solvers
                SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared)
blocksim_framework_layer(jacobian jacobian
  PUBLIC blocksim::model blocksim::solvers)
blocksim_framework_layer(simulation simulation
  PUBLIC blocksim::model blocksim::jacobian blocksim::solvers)
blocksim_framework_layer(loader loader
  PUBLIC blocksim::model blocksim::simulation
  PRIVATE tinyxml2::tinyxml2)
# fmt gives the CSV's digits (io/shortest_double.h); the report embeds the plotting library web/report installs
# (io/report_assets.cmake). All private: no installed header includes them.
blocksim_framework_layer(io io
  PUBLIC blocksim::simulation
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json fmt::fmt)
include(io/report_assets.cmake)
# The optional back-ends of io (framework/module.h), loaded when used: HDF5 and matio
# write the binary run files, libgvc draws diagrams in the process (io/graphviz_render.h).
blocksim_module(hdf5 io/hdf5/hdf5_module.cpp LINK blocksim::io HDF5::HDF5)
blocksim_module(mat io/mat/mat_module.cpp LINK blocksim::io PkgConfig::MATIO)
blocksim_module(graphviz io/graphviz/graphviz_module.cpp LINK blocksim::io PkgConfig::GVC)
blocksim_framework_layer(studies studies
  PUBLIC blocksim::loader blocksim::io blocksim::simulation
  PRIVATE Threads::Threads Eigen3::Eigen)
# NLopt's searches for `tune` and fit's first stage (studies/tuner.h), and Ceres'
# Levenberg-Marquardt for `fit` (studies/least_squares.h), loaded when they run.
blocksim_module(nlopt studies/nlopt/nlopt_module.cpp LINK blocksim::studies NLopt::nlopt)
blocksim_module(ceres studies/ceres/ceres_module.cpp LINK blocksim::studies Ceres::ceres)
blocksim_framework_layer(embed embed
  PUBLIC blocksim::studies)

blocksim_framework_layer(analysis analysis
  PUBLIC blocksim::studies Eigen3::Eigen)
blocksim_framework_layer(cluster cluster
  PUBLIC blocksim::studies
  PRIVATE Threads::Threads)
# Open MPI is the module "mpi" (cluster/message_transport.h), loaded when a launcher
# started the process.
if(MPI_CXX_FOUND)
  blocksim_module(mpi cluster/mpi/mpi_module.cpp LINK blocksim::cluster MPI::MPI_CXX)
  target_compile_definitions(blocksim_cluster PRIVATE BLOCKSIM_HAVE_MPI=1)
endif()

# Everything above, for programs that use the whole framework.
add_library(blocksim_framework INTERFACE)
add_library(blocksim::framework ALIAS blocksim_framework)
set_target_properties(blocksim_framework PROPERTIES EXPORT_NAME framework)
target_link_libraries(blocksim_framework INTERFACE blocksim::analysis blocksim::embed blocksim::cluster)

# Test support: runs one block alone (framework/testing/).
add_library(blocksim_testing SHARED testing/block_harness.cpp testing/partials_check.cpp)
add_library(blocksim::testing ALIAS blocksim_testing)
blocksim_shared_library(blocksim_testing testing)
target_link_libraries(blocksim_testing PUBLIC blocksim::framework PRIVATE blocksim::warnings)
