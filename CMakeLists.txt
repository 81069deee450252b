cmake_minimum_required(VERSION 3.20)
project(laden VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(LADEN_NATIVE "Compile with -march=native (not portable)" OFF)
option(LADEN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LADEN_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
# make test-sanitize: AddressSanitizer + UndefinedBehaviorSanitizer, any
# report ends the process (a failed test).
option(LADEN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# make fuzz: libFuzzer targets in fuzz/ (Clang), the libraries instrumented
# for coverage and sanitised.
option(LADEN_FUZZ "Build the libFuzzer targets (Clang)" OFF)
if(LADEN_SANITIZE OR LADEN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LADEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LADEN_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# The lane packs are always inlined: GCC's note that the ABI for passing
# 32-byte vectors changed in GCC 4.6 (-Wpsabi) does not apply to them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-psabi)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(LADEN_NATIVE)
  add_compile_options(-march=native)
endif()
# The vector lanes (docs/architecture.md, "Vector lanes"): on other processors
# than x86 no contraction into FMA, as x86's baseline has none, so the DEM's
# lanes stay bit for bit the scalar law there too.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  add_compile_options(-ffp-contract=off)
endif()
option(LADEN_GENERIC_LANES "Only the generic vector-lane builds, also on x86 (the path of other processors)" OFF)
if(LADEN_GENERIC_LANES)
  add_compile_definitions(LADEN_GENERIC_LANES)
  add_compile_options(-Wno-psabi)  # on x86: packs of 4 and 8 lanes passed without AVX (inlined, no call ABI)
endif()

find_package(OpenMP REQUIRED)
# Debian's OpenMPI (libopenmpi-dev): one build runs on one rank or, under mpirun, on many.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
# Debian's libhypre-dev (no package file of its own: cmake/FindHYPRE.cmake):
# the structured multigrid behind the FVM's hypre_* linear solvers.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(HYPRE REQUIRED)

add_subdirectory(src)
if(LADEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LADEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LADEN_FUZZ)
  add_subdirectory(fuzz)
endif()
# The Python module `laden` (python/, pybind11): built where pybind11 is
# installed, except in sanitised builds (an extension Python cannot load).
find_path(LADEN_PYBIND11_INCLUDE pybind11/pybind11.h)
if(LADEN_PYBIND11_INCLUDE AND NOT (LADEN_SANITIZE OR LADEN_FUZZ))
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(LADEN_BUILD_PYTHON "Build the Python module laden (pybind11)" ${python_default})
if(LADEN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
