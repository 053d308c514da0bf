# `tools/package`: a Debian package of the installed tree (CPack, DEB generator),
# blocksim_<version>_amd64.deb. Depends: the shared libraries the binaries use
# (dpkg-shlibdeps) and the -dev packages the CMake package needs again
# (find_dependency in blocksimConfig.cmake), so find_package(blocksim) works on a
# machine that installed only this package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME blocksim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "blocksim")
set(CPACK_PACKAGE_CONTACT "blocksim maintainers <blocksim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "block-diagram simulator for physical control systems (C++ library and command)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# HDF5, matio, libgvc, Ceres, Open MPI and cpp-httplib are inside the back-end modules
# (lib/blocksim/*.so, framework/module.h): dpkg-shlibdeps adds their runtime libraries,
# and the CMake package does not need their -dev files.
# find_dependency(SUNDIALS) and (Eigen3), plus the compiler and CMake a block library is built with.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libsundials-dev, libsuitesparse-dev, libeigen3-dev, cmake (>= 3.24), g++")
# The module blocksim_mpi links Open MPI's library (a shlibdeps Depends); running on
# several ranks also takes its launcher, mpirun (docs/cluster.md).
set(recommends "")
if(MPI_CXX_FOUND)
  list(APPEND recommends "openmpi-bin")
endif()
# The Python module (python/) is built for one interpreter version and imports NumPy.
if(TARGET blocksim_python)
  list(APPEND recommends "python3 (>= ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})"
       "python3 (<< ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}.99)" "python3-numpy")
endif()
list(JOIN recommends ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
include(CPack)
