# The test executables are compiled in unity batches (tests/CMakeLists.txt,
# BLOCKSIM_UNITY_TESTS): several test files in one translation unit. An anonymous
# namespace is then shared by the whole batch, so two files' helpers of the same name
# collide, or worse, one file silently calls the other's overload. Every test file
# keeps its helpers in a namespace named after the file (foo_test.cpp: namespace
# foo_test); this check says which file does not, before a batch that happens to
# group two of them fails to compile.
#
#   cmake -DROOT=<source dir> -P tools/checks/test_namespaces.cmake
cmake_minimum_required(VERSION 3.24)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source dir> -P test_namespaces.cmake")
endif()
file(GLOB_RECURSE test_files RELATIVE ${ROOT} ${ROOT}/tests/*_test.cpp)
set(violations "")
foreach(file IN LISTS test_files)
  file(STRINGS ${ROOT}/${file} anonymous REGEX "^(namespace[ \t]*\\{|static[ \t])")
  if(anonymous)
    get_filename_component(stem ${file} NAME_WE)
    list(APPEND violations "${file}: file-local helpers in an anonymous namespace or static at namespace scope, put them in `namespace ${stem} {`")
  endif()
endforeach()
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "test files not safe for unity batches:\n  ${text}")
endif()
list(LENGTH test_files n)
message(STATUS "${n} test files, each with its helpers in its own namespace")
