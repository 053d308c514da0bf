include(GoogleTest)
add_subdirectory(plugins)
# Unity batches (BLOCKSIM_UNITY_BUILD, the top CMakeLists.txt): each test file keeps its
# helpers in a namespace named after the file, so batched files cannot collide
# (TestNamespacesCheck below). A file with its own compile definitions is compiled on
# its own (CMake does that).
# One test executable per source area; each file there is a suite.
foreach(area framework analysis blocks models diagrams cluster tools)
  file(GLOB_RECURSE area_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(area_tests)
    add_executable(${area}_tests ${area_tests})
    blocksim_unity_batches(${area}_tests)
    # tinyxml2: suites that check that a written SVG or XML file parses.
    target_link_libraries(${area}_tests PRIVATE blocksim::all blocksim::testing GTest::gtest_main
                          GTest::gmock blocksim::warnings tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
    target_compile_definitions(${area}_tests PRIVATE
      BLOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BLOCKSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_dependencies(${area}_tests test_plugins blocksim_modules)
    if(area STREQUAL "tools")
      target_link_libraries(${area}_tests PRIVATE blocksim::baseline blocksim::paper blocksim_fuzz_targets)
      # cli_test runs the `blocksim` command itself.
      add_dependencies(${area}_tests blocksim)
      # mpi_cli_test runs it under mpirun (skipped when Open MPI is absent).
      if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
        target_compile_definitions(${area}_tests PRIVATE BLOCKSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
      endif()
    endif()
    if(area STREQUAL "tools")
      # The mpirun suite starts 2-3 ranks on the 2 cores, so its tests take a lock
      # that keeps them from oversubscribing each other (and OutOfTreeExample's
      # mpirun) under ctest -j; other tests still run beside them.
      gtest_discover_tests(${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                           TEST_FILTER "-MpiCli.*:ReportBrowser.*")
      # The report in headless chromium (tests/tools/report_browser_test.cpp).
      gtest_discover_tests(${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                           TEST_FILTER "ReportBrowser.*" PROPERTIES TIMEOUT 120 LABELS browser)
      gtest_discover_tests(${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                           TEST_FILTER "MpiCli.*" PROPERTIES RESOURCE_LOCK mpirun TIMEOUT 120 LABELS mpi)
    else()
      gtest_discover_tests(${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# The plugin suites find the test block libraries (tests/plugins/) here.
set_property(SOURCE framework/plugin_test.cpp tools/plugin_cli_test.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS BLOCKSIM_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
set_property(SOURCE tools/plugin_cli_test.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${PROJECT_BINARY_DIR}/generated)

# Each test file's helpers in a namespace of its own, so unity batches cannot collide.
add_test(NAME TestNamespacesCheck COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/tools/checks/test_namespaces.cmake)

# The benchmarks are not tests; this only checks that bench_actuator still runs (one
# short case, one repetition: a few milliseconds).
if(TARGET bench_actuator)
  add_test(NAME BenchActuatorSmoke COMMAND bench_actuator --reps 1 --case E1a)
endif()

# framework/README.md's layers: no include goes up the stack.
add_test(NAME LayeringCheck COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/tools/checks/layering.cmake)

# docs/extending.md's out-of-tree flow against an installed prefix (a minute or so:
# it builds the example and the new-block skeleton).
add_test(NAME OutOfTreeExample COMMAND ${PROJECT_SOURCE_DIR}/tools/checks/out_of_tree.sh
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(OutOfTreeExample PROPERTIES TIMEOUT 900 RESOURCE_LOCK mpirun LABELS packaging)

# Long runs (docs/outputs.md): HDF5 and MAT outputs read back with h5py and
# scipy.io.loadmat, and SIGINT/SIGTERM at each phase of run, sweep and tune.
# Debian's interpreter, whose python3-h5py and python3-scipy tools/bootstrap installs.
set(long_runs_python ${PYTHON_EXECUTABLE})
if(NOT long_runs_python)
  set(long_runs_python /usr/bin/python3)
endif()
if(EXISTS ${long_runs_python})
  add_test(NAME LongRunsCli
           COMMAND ${CMAKE_COMMAND} -E env BLOCKSIM_COMMAND=$<TARGET_FILE:blocksim>
                   ${long_runs_python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools/long_runs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(LongRunsCli PROPERTIES TIMEOUT 600 LABELS "python;slow")
endif()

# blocksim serve against a real server process (tests/serve, pytest): the token, the
# folder's bounds, request limits, the API's answers against `blocksim run`.
# Debian's interpreter (its python3-pytest), as the Python module's tests use.
if(PYTHON_EXECUTABLE)
  set(BLOCKSIM_PYTHON3 ${PYTHON_EXECUTABLE})
else()
  find_program(BLOCKSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
if(BLOCKSIM_PYTHON3)
  add_test(NAME ServeApi
           COMMAND ${CMAKE_COMMAND} -E env BLOCKSIM_COMMAND=$<TARGET_FILE:blocksim>
                   BLOCKSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   ${BLOCKSIM_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/serve
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ServeApi PROPERTIES TIMEOUT 300 LABELS serve)
endif()

# The end-to-end browser test (web/editor/tests/editor.browser.mjs): Debian's chromium driven by
# playwright-core; skipped (exit 77) when chromium is not installed.
if(BLOCKSIM_EDITOR_BUILT AND EXISTS ${PROJECT_SOURCE_DIR}/web/editor/node_modules/playwright-core)
  # Run twice at most: about one run in eight times out waiting for the verdict after a
  # bad parameter is fixed (web/editor/tests/editor.browser.mjs prints what the page shows
  # then); the cause is not found yet (issue 15's note), and the retry says so loudly.
  add_test(NAME EditorBrowser
           COMMAND sh -c "\"$0\" \"$@\" || { s=$?; [ $s -eq 77 ] && exit 77; echo 'EditorBrowser: FAILED ONCE, retrying (known flake, issue 15)'; \"$0\" \"$@\"; }"
                   ${CMAKE_COMMAND} -E env BLOCKSIM_COMMAND=$<TARGET_FILE:blocksim>
                   BLOCKSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR} BLOCKSIM_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts/editor
                   ${BLOCKSIM_NODE} ${PROJECT_SOURCE_DIR}/web/editor/tests/editor.browser.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web/editor)
  # RUN_SERIAL: chromium and the solver runs it starts are slow beside the rest of the suite.
  set_tests_properties(EditorBrowser PROPERTIES TIMEOUT 300 LABELS browser SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
