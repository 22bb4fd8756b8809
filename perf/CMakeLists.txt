add_executable(wisp_bench bench_wcsph.cpp)
target_link_libraries(wisp_bench PRIVATE wisp_core)
