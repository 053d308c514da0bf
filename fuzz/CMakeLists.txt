# libFuzzer targets (tools/fuzz links them in build-asan/, tools/sanitizer-build:
# Debian's clang, -DBLOCKSIM_FUZZ=ON, the whole project compiled with
# -fsanitize=fuzzer-no-link,address,undefined so that libFuzzer sees its coverage).
# Each target's body is a function of fuzz_targets.h, compiled here with only the
# layers it needs (the expression target builds in a minute); the normal build also
# has them all in blocksim_fuzz_targets for tests/tools/fuzz_regressions_test.cpp.
function(blocksim_fuzz_target name)
  add_executable(fuzz_${name} fuzz_main.cpp ${name}_fuzz.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE BLOCKSIM_FUZZ_TARGET=${name}_input)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
endfunction()

blocksim_fuzz_target(expression blocksim::api)
blocksim_fuzz_target(xml_loader blocksim::all)
blocksim_fuzz_target(parameter_file blocksim::all)
blocksim_fuzz_target(cli_options blocksim::cli)
