cmake_minimum_required(VERSION 3.25)
project(wisp VERSION 0.1.0 LANGUAGES C CXX)

# On by default, as GROMACS does: the build is for the machine it is built on (wider vectors;
# about 10 % off a WCSPH step here, perf/README.md). -DWISP_NATIVE=OFF builds for any x86-64.
option(WISP_NATIVE "Optimise for the CPU of the building machine (-march=native); OFF: runs on any x86-64" ON)
option(WISP_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The installed wisp keeps the run path to Debian's HDF5 (serial) and Open MPI libraries.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)
# hypre from Debian (libhypre-dev) is built with MPI; one rank is used.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)

add_library(wisp_core STATIC
  src/particles/cell_grid.cpp
  src/particles/neighbour_list.cpp
  src/particles/scene_setup.cpp
  src/particles/world.cpp
  src/walls/mirror_walls.cpp
  src/walls/solid_walls.cpp
  src/schemes/scheme_dispatch.cpp
  src/schemes/dispatch_wcsph_cubic.cpp
  src/schemes/dispatch_wcsph_wendland.cpp
  src/schemes/simulation.cpp
  src/pressure/pressure_poisson.cpp
  src/pressure/ppe_solver_hypre.cpp
  src/pressure/frozen_row_layout.cpp
  src/pressure/ppe_solver_eigen.cpp
  src/ranks/decomposition.cpp
  src/ranks/rank_team.cpp
  io/case_file.cpp
  io/case_keys.cpp
  io/probes.cpp
  io/result_file.cpp
  io/result_info.cpp
  io/restart.cpp)
target_include_directories(wisp_core PUBLIC src src/particles src/schemes src/pressure src/walls src/ranks kernels io)
# Third-party headers as system headers: hypre's internal ones (ppe_solver_hypre.cpp) warn under -Wextra.
target_include_directories(wisp_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS} ${HYPRE_INCLUDE_DIR})
target_link_libraries(wisp_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen ${HDF5_C_LIBRARIES} tomlplusplus::tomlplusplus
                      ${HYPRE_LIBRARY} MPI::MPI_CXX MPI::MPI_C)
# No errno from sqrt: lets the kernel loops vectorise (wisp never reads errno).
target_compile_options(wisp_core PUBLIC -Wall -Wextra -fno-math-errno)
if(WISP_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native WISP_HAVE_MARCH_NATIVE)
  if(WISP_HAVE_MARCH_NATIVE)
    target_compile_options(wisp_core PUBLIC -march=native)
    # GCC 12 warns inside its own AVX-512 header on Eigen's vector reductions (a false
    # positive of -Wmaybe-uninitialized, Eigen's BiCGSTAB norms); only that file includes them.
    set_source_files_properties(src/pressure/ppe_solver_eigen.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  else()
    message(WARNING "WISP_NATIVE: the compiler does not take -march=native; building for any CPU of its target")
  endif()
endif()
if(WISP_SANITIZE)
  target_compile_options(wisp_core PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(wisp_core PUBLIC -fsanitize=address,undefined)
endif()

add_executable(wisp src/main.cpp)
target_link_libraries(wisp PRIVATE wisp_core)

add_subdirectory(perf)

# cmake --install build --prefix DIR: the engine, the Python reader and plotter (and their
# commands wisp-read, wisp-plot), and the case files. The package goes where Debian's
# python3 looks under /usr/local; under another prefix, PYTHONPATH=DIR/${WISP_PYTHON_DIR}
# lets a script import it (the two commands find it on their own).
find_program(WISP_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(WISP_DEBIAN_PYTHON)
  execute_process(COMMAND ${WISP_DEBIAN_PYTHON} -c "import sys; print(f'python3.{sys.version_info.minor}')"
                  OUTPUT_VARIABLE WISP_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
else()
  set(WISP_PYTHON_VERSION python3)
endif()
set(WISP_PYTHON_DIR lib/${WISP_PYTHON_VERSION}/dist-packages CACHE STRING "where the Python package installs, under the prefix")
install(TARGETS wisp RUNTIME DESTINATION bin)
install(DIRECTORY io/python/wisp_reader DESTINATION ${WISP_PYTHON_DIR} PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY cases/reference/ DESTINATION ${WISP_PYTHON_DIR}/wisp_reader/reference)
install(DIRECTORY cases/ DESTINATION share/wisp/cases)
foreach(command wisp-read wisp-plot)
  if(command STREQUAL wisp-read)
    set(WISP_MODULE wisp_reader.__main__)
  else()
    set(WISP_MODULE wisp_reader.plot)
  endif()
  set(WISP_COMMAND ${command})
  set(WISP_SOURCE_PYTHON ${CMAKE_CURRENT_SOURCE_DIR}/io/python)
  # Executable in the build folder too: build/wisp-plot runs from the source tree.
  configure_file(io/python/bin/launcher.py.in ${CMAKE_CURRENT_BINARY_DIR}/${command} @ONLY
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/${command} DESTINATION bin)
endforeach()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
