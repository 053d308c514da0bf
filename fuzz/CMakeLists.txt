# libFuzzer targets (tools/fuzz builds them in build-fuzz/ with Debian's clang and
# -DBLOCKSIM_FUZZ=ON; the whole project is then compiled with
# -fsanitize=fuzzer-no-link,address,undefined so that libFuzzer sees its coverage).
# Each target's body is a function of fuzz_targets.h; tests/fuzz_regressions_test.cpp
# runs the inputs they found through the same functions in the normal suite.
foreach(target xml_loader expression parameter_file cli_options)
  add_executable(fuzz_${target} fuzz_main.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE BLOCKSIM_FUZZ_TARGET=${target}_input)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE blocksim_fuzz_targets)
endforeach()
