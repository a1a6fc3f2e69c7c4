# bedflow: CFD-DEM of fines hold-up in packed beds (LIGGGHTS + OpenFOAM) and
# a separate material-analysis library.
#
# Builds everything that CMake can build: the LIGGGHTS plugins and the
# liggghts-bedflow driver, the coupling library, the material-analysis library
# and CLI, and the GoogleTest suites. The OpenFOAM solver is built by wmake
# (see Allwmake), against the kit that etc/install-dependencies prepares.
cmake_minimum_required(VERSION 3.18)
project(bedflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BEDFLOW_BUILD_TESTS "Build the GoogleTest suites and case tests" ON)
option(BEDFLOW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# Everything the project builds lands in platforms/, which etc/bashrc puts on
# PATH and LD_LIBRARY_PATH.
set(BEDFLOW_PLATFORM_DIR "${PROJECT_SOURCE_DIR}/platforms" CACHE PATH
    "Where executables (bin/) and libraries (lib/) are written")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${BEDFLOW_PLATFORM_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${BEDFLOW_PLATFORM_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_BUILD_RPATH "${BEDFLOW_PLATFORM_DIR}/lib")

add_compile_options(-Wall -Wextra)
if(BEDFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(BEDFLOW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(coupling)
add_subdirectory(material_analysis)
add_subdirectory(liggghts_plugins)
if(BEDFLOW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
