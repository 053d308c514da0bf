# Block libraries for the plugin tests (tests/framework/plugin_test.cpp,
# tests/tools/plugin_cli_test.cpp), built with the package's own
# blocksim_add_block_library:
#   search_path/libtest_scale_blocks.so  ScaleBy, alone in its directory (BLOCKSIM_PLUGIN_PATH)
#   libtest_twin_blocks.so               ScaleBy again: a type defined twice
#   libtest_gain_blocks.so               "Gain", the name of a built-in block
#   libtest_old_abi_blocks.so            ScaleByOld, with the ABI tag of blocksim 0.1
set(plugin_dir ${CMAKE_CURRENT_BINARY_DIR})
blocksim_add_block_library(test_scale_blocks SOURCES scale_by.cpp OUTPUT_DIRECTORY ${plugin_dir}/search_path)
blocksim_add_block_library(test_twin_blocks SOURCES scale_by.cpp OUTPUT_DIRECTORY ${plugin_dir})
blocksim_add_block_library(test_gain_blocks SOURCES scale_by.cpp OUTPUT_DIRECTORY ${plugin_dir})
target_compile_definitions(test_gain_blocks PRIVATE TEST_BLOCK_NAME="Gain")
blocksim_add_block_library(test_old_abi_blocks SOURCES scale_by.cpp OUTPUT_DIRECTORY ${plugin_dir})
target_compile_definitions(test_old_abi_blocks PRIVATE TEST_BLOCK_NAME="ScaleByOld" BLOCKSIM_PLUGIN_TEST_AS_VERSION_0_1)
add_custom_target(test_plugins DEPENDS test_scale_blocks test_twin_blocks test_gain_blocks test_old_abi_blocks)
