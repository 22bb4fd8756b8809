add_executable(wisp_bench bench_wcsph.cpp)
target_compile_definitions(wisp_bench PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wisp_bench PRIVATE wisp_core)

add_executable(wisp_bench_ppe bench_ppe.cpp)
target_compile_definitions(wisp_bench_ppe PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wisp_bench_ppe PRIVATE wisp_core)

add_executable(wisp_bench_isph bench_isph.cpp)
target_compile_definitions(wisp_bench_isph PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wisp_bench_isph PRIVATE wisp_core)
