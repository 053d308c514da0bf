cmake_minimum_required(VERSION 3.24)
project(blocksim VERSION 0.2 LANGUAGES C CXX)  # C: FindHDF5 checks its library with the C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
include(GNUInstallDirs)
# The framework and the block libraries are shared (one block registry for the
# program and the block libraries it loads at run time); installed programs find
# them relative to themselves, so an installed tree can be moved.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(cmake/BlocksimLibraries.cmake)
include(cmake/blocksim_block_library.cmake)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Release, but with assertions on: the engine's invariants are cheap to check.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

find_package(PkgConfig REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS graph)
find_package(tinyxml2 REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)  # libceres-dev 2.1: Levenberg-Marquardt of `blocksim fit`
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)  # libfmt-dev: Dragonbox digits of the CSV values (framework/io/shortest_double.h)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)
# Open MPI (libopenmpi-dev, which tools/bootstrap installs): `sweep` and `tune` over
# the ranks of an MPI job. Without it blocksim builds and runs as one rank.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the removed C++ bindings
find_package(MPI COMPONENTS CXX)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
find_package(HDF5 REQUIRED COMPONENTS C)                   # run --out FILE.h5 (framework/io/hdf5_row_writer.h)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)    # run --out FILE.mat (framework/io/mat_row_writer.h)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)  # libgraphviz-dev: blocksim draw, the report
# cpp-httplib (libcpp-httplib-dev): `blocksim serve`. Debian builds it as a shared
# library with OpenSSL, zlib and brotli; its .pc file carries the matching defines.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(blocksim_warnings INTERFACE)
# -Wno-restrict: g++ 12 misreports std::string concatenation (GCC bug 105329).
target_compile_options(blocksim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-restrict)
add_library(blocksim::warnings ALIAS blocksim_warnings)

# Unity batches for the test executables and the command line: their files are compiled
# a few at a time in one translation unit, so gtest's, CLI11's and the framework's headers
# are parsed once per batch instead of once per file. They are most of a build from
# nothing, and CI builds twice (release, sanitizers): the test objects took about 60 %
# less CPU (1,500 s to about 500 s, release). Off for the quickest rebuild of one file.
option(BLOCKSIM_UNITY_BUILD "compile the tests and the command line in unity batches" ON)
set(BLOCKSIM_UNITY_BATCH 8 CACHE STRING "source files per unity batch")
function(blocksim_unity_batches target)
  if(BLOCKSIM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${BLOCKSIM_UNITY_BATCH})
  endif()
endfunction()

add_subdirectory(framework)
add_subdirectory(blocks)
add_subdirectory(models)
# Everything a blocksim program links: the framework and the built-in blocks (which
# register themselves when loaded; see cmake/BlocksimLibraries.cmake).
add_library(blocksim_all INTERFACE)
target_link_libraries(blocksim_all INTERFACE blocksim::blocks blocksim::models blocksim::framework)
add_library(blocksim::all ALIAS blocksim_all)

add_subdirectory(tools)
add_subdirectory(web/editor)  # the browser editor's files, when npm has installed its packages

# The fuzz targets' bodies, for the fuzzers and for the regression test of what they
# found; the libFuzzer executables only in the fuzz build (tools/fuzz, clang).
add_library(blocksim_fuzz_targets STATIC fuzz/xml_loader_fuzz.cpp fuzz/expression_fuzz.cpp
            fuzz/parameter_file_fuzz.cpp fuzz/cli_options_fuzz.cpp)
target_link_libraries(blocksim_fuzz_targets PUBLIC blocksim::cli PRIVATE blocksim::warnings)
option(BLOCKSIM_FUZZ "build the libFuzzer targets of fuzz/" OFF)
if(BLOCKSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)

# The Python module (python/, docs/python.md): built when pybind11 and Python's
# development files are there (tools/bootstrap installs them), skipped otherwise.
option(BLOCKSIM_PYTHON "build the blocksim Python module (needs pybind11-dev, python3-dev)" ON)
if(BLOCKSIM_PYTHON)
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)  # Debian's, whose NumPy the module uses (DESIGN.md)
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "blocksim: pybind11 or Python development files not found; the Python module is not built")
  endif()
endif()

include(cmake/install.cmake)
