cmake_minimum_required(VERSION 3.18)
project(cfddem VERSION 0.1.0 DESCRIPTION "CFD-DEM cell size and void-fraction advice, with the solver that proves it" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CFDDEM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(CFDDEM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CFDDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (.ci/run: build-asan)" OFF)
option(CFDDEM_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang only; .ci/run: build-fuzz)" OFF)

if(CFDDEM_SANITIZE OR CFDDEM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CFDDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CFDDEM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Instruction set. cfddem is built where it runs, so the default is this machine's (-march=native):
# the DEM contact loop gains from FMA and AVX2 (reports/generated/dem/throughput.md). AVX-512 is
# left out: GCC 12 warns falsely inside avx512fintrin.h (-Wmaybe-uninitialized) on Eigen's code. "portable" keeps the compiler's default target (binaries for other machines).
set(CFDDEM_ARCH "native" CACHE STRING "-march value for every target, or \"portable\" for the compiler's default")
if(NOT CFDDEM_ARCH STREQUAL "portable")
  include(CheckCXXCompilerFlag)
  # One cached result per value, so that changing CFDDEM_ARCH checks the new value.
  string(MAKE_C_IDENTIFIER "CFDDEM_HAS_MARCH_${CFDDEM_ARCH}" cfddem_march_check)
  check_cxx_compiler_flag("-march=${CFDDEM_ARCH}" ${cfddem_march_check})
  if(NOT ${cfddem_march_check})
    message(FATAL_ERROR "CFDDEM_ARCH=${CFDDEM_ARCH}: the compiler rejects -march=${CFDDEM_ARCH}; use -DCFDDEM_ARCH=portable")
  endif()
  add_compile_options(-march=${CFDDEM_ARCH})
  check_cxx_compiler_flag("-mno-avx512f" CFDDEM_HAS_NO_AVX512)
  if(CFDDEM_HAS_NO_AVX512)
    add_compile_options(-mno-avx512f)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CfddemModule)

# Debian 12 packages only (see .ci/install-deps).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of checkpoints
find_program(CFDDEM_GNUPLOT gnuplot DOC "gnuplot used for figures (found at run time on PATH if not set)")
if(NOT CFDDEM_GNUPLOT)
  set(CFDDEM_GNUPLOT gnuplot)
endif()

add_subdirectory(solver)
add_subdirectory(literature)
add_subdirectory(studies)
add_subdirectory(reports)

if(CFDDEM_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()

if(CFDDEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
