# The paper's experiments as a library: `blocksim reproduce-paper` and its benchmark.
add_library(blocksim_paper STATIC paper_experiments.cpp paper_figures.cpp)
add_library(blocksim::paper ALIAS blocksim_paper)
target_link_libraries(blocksim_paper PUBLIC blocksim::framework nlohmann_json::nlohmann_json
                      PRIVATE blocksim::warnings)
