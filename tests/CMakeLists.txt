# Tests write only here, inside the build folder, never to /tmp.
set(WISP_TEST_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${WISP_TEST_SCRATCH})

# doctest's main, built once for all of them (with wisp_core's flags: -march, sanitizers).
add_library(wisp_test_main STATIC test_main.cpp)
target_include_directories(wisp_test_main PRIVATE ${DOCTEST_INCLUDE_DIR})
target_link_libraries(wisp_test_main PRIVATE wisp_core)

# Each file is one doctest executable, registered with CTest.
set(WISP_TESTS test_kernels test_operators test_neighbours test_threads test_case_file test_case_keys test_ranks
               test_output test_hydrostatic test_dambreak_dry test_isph_ppe test_kernel_correction test_effective_viscosity test_tensile test_repulsive
               test_density_diffusion test_elliptical_drop test_free_surface test_shifting test_walls test_verlet test_dual_stepping test_riemann test_obstacles test_sloshing test_moving_walls)
foreach(name ${WISP_TESTS})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${DOCTEST_INCLUDE_DIR})
  target_compile_definitions(${name} PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               WISP_TEST_SCRATCH="${WISP_TEST_SCRATCH}")
  target_link_libraries(${name} PRIVATE wisp_core wisp_test_main)
  add_test(NAME ${name} COMMAND ${name})
endforeach()
set_tests_properties(test_threads PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
# The same comparisons when OpenMP gives a smaller team than asked for (a thread limit, dynamic
# teams): every block of cells is still computed, and the particles are the same bit for bit.
add_test(NAME test_threads_small_team COMMAND test_threads)
set_tests_properties(test_threads_small_team PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_THREAD_LIMIT=1;OMP_DYNAMIC=true")

# One case on 2 and 3 MPI ranks against one process (its own main: MPI_Init).
add_executable(test_across_ranks test_across_ranks.cpp)
target_include_directories(test_across_ranks PRIVATE ${DOCTEST_INCLUDE_DIR})
target_compile_definitions(test_across_ranks PRIVATE WISP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WISP_TEST_SCRATCH="${WISP_TEST_SCRATCH}")
target_link_libraries(test_across_ranks PRIVATE wisp_core)
find_program(WISP_MPIRUN mpirun REQUIRED)
foreach(ranks 2 3)
  add_test(NAME test_across_ranks_${ranks} COMMAND ${WISP_MPIRUN} --oversubscribe -np ${ranks} $<TARGET_FILE:test_across_ranks>)
  set_tests_properties(test_across_ranks_${ranks} PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
                                                             PROCESSORS ${ranks})
endforeach()

# The command line as users meet it: exit codes, messages, files written or not.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
# docs/case-keys.md against the engine's table of keys (wisp check --keys).
add_test(NAME case_keys_doc COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/case_keys_doc.py $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR})
# Every relative link of README.md, docs/ and perf/ names a file and heading that exist.
add_test(NAME docs_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_links.py ${PROJECT_SOURCE_DIR})
# ParaView renders a run's .xdmf (skipped where ParaView is not installed).
add_test(NAME paraview COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
set_tests_properties(paraview PROPERTIES SKIP_RETURN_CODE 77)
# The Python reader and the plotting script on a short run (Debian's python3).
add_test(NAME python_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
# cmake --install into a fresh prefix, and the installed commands and package at work.
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                              ${WISP_PYTHON_DIR} ${WISP_TEST_SCRATCH})
# The study commands (perf/run_vs_error.py, perf/stability.py) on their --quick corner.
add_test(NAME study_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_quick_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR}
                                   ${WISP_TEST_SCRATCH})
# The benchmark's tables (phases, and both schemes' option costs in turns) on a few steps, and
# perf/ranks.py's (ranks against threads).
add_test(NAME bench_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.sh $<TARGET_FILE:wisp_bench> ${PROJECT_SOURCE_DIR}
                                   ${WISP_TEST_SCRATCH})
set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT "WISP_EXECUTABLE=$<TARGET_FILE:wisp>")
# Restarts: N + N steps equal 2N bit for bit, both schemes, dummy and mirror walls; refusals.
add_test(NAME restart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
# SIGKILL at three moments: every complete frame readable and equal to a clean run's; a restart finishes it.
add_test(NAME kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
# Long-run health, about 3.5 minutes: not in CI's run (ctest -LE soak); run it with ctest -L soak.
add_test(NAME soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.sh $<TARGET_FILE:wisp> ${PROJECT_SOURCE_DIR} ${WISP_TEST_SCRATCH})
set_tests_properties(soak PROPERTIES LABELS soak TIMEOUT 3600)
