# Hand-coded baseline actuator (MODEL.md 1-2 as one right-hand side on CVODE):
# independent of the block framework, to cross-check it and to benchmark against.
add_library(blocksim_baseline STATIC baseline_actuator.cpp)
add_library(blocksim::baseline ALIAS blocksim_baseline)
target_include_directories(blocksim_baseline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blocksim_baseline
  PUBLIC SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
         SUNDIALS::sunlinsoldense_shared
  PRIVATE blocksim::warnings)
