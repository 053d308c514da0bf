# The layering rule of framework/README.md as a test: every #include "framework/..."
# in a framework layer, a block library or a model library names a layer that its
# own layer may use. The link already fails for a call that goes up the stack; this
# also catches an include of a higher layer's header that only uses its types.
#
#   cmake -DROOT=<source dir> -P tools/checks/layering.cmake
cmake_minimum_required(VERSION 3.24)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source dir> -P layering.cmake")
endif()

# What each layer may include (its own folder, and what it links, transitively).
set(allowed_api        api)
set(allowed_model      api model)
set(allowed_solvers    api solvers)
set(allowed_jacobian   api model solvers jacobian)
set(allowed_simulation api model solvers jacobian simulation)
set(allowed_loader     api model solvers jacobian simulation loader)
set(allowed_io         api model solvers jacobian simulation io)
set(allowed_studies    api model solvers jacobian simulation loader io studies)
set(allowed_embed      api model solvers jacobian simulation loader io studies embed)
set(allowed_analysis   api model solvers jacobian simulation loader io studies analysis)
set(allowed_cluster    api model solvers jacobian simulation loader io studies cluster)
set(allowed_testing    api model solvers jacobian simulation loader io studies analysis embed testing)
set(allowed_blocks     api)

set(layers model solvers jacobian simulation loader io studies analysis embed cluster testing)
set(violations "")

function(check_file file layer)
  file(STRINGS "${file}" includes REGEX "^#include \"framework/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"framework/([^\"]*)\".*" "\\1" header "${line}")
    if(header MATCHES "^([a-z_]+)/")
      set(target "${CMAKE_MATCH_1}")
    else()
      set(target api)
    endif()
    if(NOT target IN_LIST allowed_${layer})
      file(RELATIVE_PATH rel "${ROOT}" "${file}")
      set(violations "${violations}\n  ${rel} (${layer}) includes framework/${header} (${target})" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

file(GLOB top_files "${ROOT}/framework/*.h" "${ROOT}/framework/*.cpp")
foreach(f IN LISTS top_files)
  check_file("${f}" api)
endforeach()
foreach(layer IN LISTS layers)
  file(GLOB_RECURSE layer_files "${ROOT}/framework/${layer}/*.h" "${ROOT}/framework/${layer}/*.cpp")
  foreach(f IN LISTS layer_files)
    check_file("${f}" ${layer})
  endforeach()
endforeach()
file(GLOB_RECURSE block_files "${ROOT}/blocks/*.h" "${ROOT}/blocks/*.cpp" "${ROOT}/models/*.h" "${ROOT}/models/*.cpp")
foreach(f IN LISTS block_files)
  check_file("${f}" blocks)
endforeach()

if(violations)
  message(FATAL_ERROR "layering violations (see framework/README.md):${violations}")
endif()
message(STATUS "layering: every framework, block and model include follows the layers")
