cmake_minimum_required(VERSION 3.16)
project(interlock VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(INTERLOCK_WERROR "Treat warnings as errors on our own targets" OFF)
option(INTERLOCK_BUILD_TESTS "Build the tests" ON)
option(INTERLOCK_BUILD_BENCH "Build the Google Benchmark target (never run by ctest)" OFF)
option(INTERLOCK_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz)" OFF)
set(INTERLOCK_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined (CGAL target gets address only)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# OpenMesh before CGAL: CGAL puts its own FindOpenMesh.cmake on the module path (TOOLCHAIN.md 2.1).
find_package(OpenMesh CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PNG REQUIRED)
# lib3mf 1.8 (Debian lib3mf-dev) has a pkg-config file that names a -lzip it does not
# need (libzip-dev is not installed with it): the library and headers directly.
find_path(LIB3MF_INCLUDE_DIR Model/COM/NMR_DLLInterfaces.h PATH_SUFFIXES lib3mf REQUIRED)
find_library(LIB3MF_LIBRARY 3MF REQUIRED)
add_library(lib3mf::lib3mf UNKNOWN IMPORTED)
set_target_properties(lib3mf::lib3mf PROPERTIES IMPORTED_LOCATION "${LIB3MF_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIB3MF_INCLUDE_DIR}")

include(cmake/interlock_flags.cmake)

add_subdirectory(src)
if(INTERLOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INTERLOCK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(INTERLOCK_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
