# The blocksim Python package: blocksim/_core (pybind11, python/src) next to the pure
# Python files of python/blocksim, assembled in <build>/python/blocksim so that
# PYTHONPATH=<build>/python imports it from the build tree. Installed into the
# interpreter's site-packages under the prefix (BLOCKSIM_PYTHON_INSTALL_DIR).
pybind11_add_module(blocksim_python MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/result.cpp src/simulation.cpp src/studies.cpp src/python_block.cpp)
set_target_properties(blocksim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/blocksim)
target_link_libraries(blocksim_python PRIVATE blocksim::all blocksim::version blocksim::warnings)
add_dependencies(blocksim_python blocksim_modules)  # the back-ends it loads when used (framework/module.h)

# The pure Python part, copied at configure time (an edit re-runs the configure).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocksim/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CMAKE_CURRENT_BINARY_DIR}/blocksim/${name} COPYONLY)
endforeach()

# lib/python3.X/dist-packages on Debian (the posix_local scheme without its "local",
# which the prefix /usr/local already says), lib/python3.X/site-packages elsewhere.
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c [=[
import sysconfig
scheme = "posix_local" if "posix_local" in sysconfig.get_scheme_names() else "posix_prefix"
path = sysconfig.get_path("platlib", scheme, vars={"base": "@P", "platbase": "@P"})
print(path.replace("@P/local/", "").replace("@P/", ""), end="")
]=] OUTPUT_VARIABLE default_python_dir RESULT_VARIABLE python_dir_status)
if(NOT python_dir_status EQUAL 0)
  set(default_python_dir ${CMAKE_INSTALL_LIBDIR}/python3/site-packages)
endif()
set(BLOCKSIM_PYTHON_INSTALL_DIR ${default_python_dir} CACHE STRING
    "where `cmake --install` puts the blocksim package, relative to the prefix")
file(RELATIVE_PATH module_to_libs /${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim /${CMAKE_INSTALL_LIBDIR})
set_target_properties(blocksim_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_libs}")
install(TARGETS blocksim_python LIBRARY DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim)
install(FILES ${package_sources} DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim)

# pytest through ctest (tools/test): the build tree's package, run from the source tree.
add_test(NAME PythonModule
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
                 BLOCKSIM_COMMAND=$<TARGET_FILE:blocksim> MPLBACKEND=Agg
                 ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(PythonModule PROPERTIES TIMEOUT 900 LABELS python)

# tools/bench/bench_python.py still runs (one repetition: a few seconds).
add_test(NAME BenchPythonSmoke
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} BLOCKSIM_COMMAND=$<TARGET_FILE:blocksim>
                 ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/bench/bench_python.py --reps 1
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchPythonSmoke PROPERTIES LABELS python)
