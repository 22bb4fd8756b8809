# The case-file fuzzer (libFuzzer, so clang), a project of its own so that the engine's
# build keeps g++ and OpenMP:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   ctest --test-dir build-fuzz -L fuzz        # 60 s of fuzzing, then the regression inputs
# WISP_FUZZ_SECONDS sets the fuzzing time. Every crash it finds is fixed and its input kept
# in regressions/, which the second test replays.
cmake_minimum_required(VERSION 3.25)
project(wisp_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(tomlplusplus REQUIRED)
set(WISP_FUZZ_SECONDS 60 CACHE STRING "how long the fuzz test runs, in seconds")
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)

add_executable(fuzz_case_file fuzz_case_file.cpp ${root}/io/case_file.cpp ${root}/io/case_keys.cpp ${root}/src/walls/solid_walls.cpp)
target_include_directories(fuzz_case_file PRIVATE ${root}/src ${root}/src/walls ${root}/io)
target_link_libraries(fuzz_case_file PRIVATE tomlplusplus::tomlplusplus)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_compile_options(fuzz_case_file PRIVATE -g -O1 ${sanitizers})
target_link_options(fuzz_case_file PRIVATE ${sanitizers})

enable_testing()
add_test(NAME fuzz_case_file COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.sh $<TARGET_FILE:fuzz_case_file>
                                     ${root} ${CMAKE_CURRENT_BINARY_DIR} ${WISP_FUZZ_SECONDS})
add_test(NAME fuzz_regressions COMMAND bash -c "$<TARGET_FILE:fuzz_case_file> ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*")
set_tests_properties(fuzz_case_file fuzz_regressions PROPERTIES LABELS fuzz)
