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

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CfddemModule)

# Debian 12 packages only (see .ci/install-deps).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt 9 REQUIRED)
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
