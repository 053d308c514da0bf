# Physical libraries; every .cpp under models/ is compiled in.
file(GLOB_RECURSE model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blocksim_models STATIC ${model_sources})
add_library(blocksim::models ALIAS blocksim_models)
target_link_libraries(blocksim_models PUBLIC blocksim::framework PRIVATE blocksim::warnings)
