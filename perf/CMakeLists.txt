add_executable(wisp_bench bench_wcsph.cpp)
target_compile_definitions(wisp_bench PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wisp_bench PRIVATE wisp_core)
