# Every .cpp under blocks/ is a block: adding one needs no edit here.
file(GLOB_RECURSE block_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blocksim_blocks SHARED ${block_sources})
add_library(blocksim::blocks ALIAS blocksim_blocks)
blocksim_shared_library(blocksim_blocks blocks)
blocksim_block_anchor(blocksim_blocks blocksim_blocks_library_anchor)
# muparser: Fcn compiles its expression with it directly.
target_link_libraries(blocksim_blocks PUBLIC blocksim::framework
                      PRIVATE blocksim::warnings PkgConfig::MUPARSER)
