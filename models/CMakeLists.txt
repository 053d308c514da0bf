# Physical libraries; every .cpp under models/ is compiled in.
file(GLOB_RECURSE model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blocksim_models SHARED ${model_sources})
add_library(blocksim::models ALIAS blocksim_models)
blocksim_shared_library(blocksim_models models)
blocksim_block_anchor(blocksim_models blocksim_models_library_anchor)
target_link_libraries(blocksim_models PUBLIC blocksim::framework PRIVATE blocksim::warnings)
