cmake_minimum_required(VERSION 3.22)
project(junction VERSION 0.1.0 DESCRIPTION "Multi-robot coordinated planning at intersections" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release, Debug, RelWithDebInfo or Sanitize (ASan+UBSan)" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Shared libraries: a plugin and the host must share one copy of the registry code.
option(BUILD_SHARED_LIBS "Build Junction's libraries as shared libraries" ON)
option(JUNCTION_BUILD_TESTS "Build the Catch2 tests" ON)
option(JUNCTION_BUILD_PYTHON "Build the Python module (needs pybind11)" ON)
option(JUNCTION_BUILD_EXAMPLES "Build the example programs of examples/" ON)
# Unity build: each library, the CLI and each test binary compiled a few sources per translation unit,
# so that their heavy headers (OMPL, Boost, CLI11, Catch2, nlohmann/json) are parsed once per batch;
# a fresh build (CI's) takes about half the CPU time. Names at file scope must then be unique per
# target, anonymous namespaces included. OFF gives faster rebuilds of a single edited file.
option(JUNCTION_UNITY_BUILD "Compile several sources per translation unit" ON)
set(JUNCTION_UNITY_BATCH 6)
# libFuzzer targets fuzz_<reader> (tests/fuzz/, docs/reliability.md): clang only; every library is
# built with the fuzzer's coverage instrumentation, so use it with CMAKE_BUILD_TYPE=Sanitize.
option(JUNCTION_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(JUNCTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "JUNCTION_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "" FORCE)

include(GNUInstallDirs)
include(cmake/JunctionPart.cmake)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_library(junction_warnings INTERFACE)
target_compile_options(junction_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)  # CommonRoad import (planners/scenario)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(ompl REQUIRED)  # gives OMPL_INCLUDE_DIRS / OMPL_LIBRARIES, no imported target

add_subdirectory(framework)
add_subdirectory(optimizers)
add_subdirectory(planners)
add_subdirectory(problems)
add_subdirectory(cli)
if(JUNCTION_BUILD_PYTHON)
  # Debian's /usr/bin/python3 (its numpy, pytest, matplotlib), not another python3 on PATH. Found here
  # so that the tests see the imported targets too.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module Development.Embed)
  find_package(pybind11 CONFIG)
  add_subdirectory(python)
endif()
if(JUNCTION_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(JUNCTION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/junctionConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/junctionConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/junction)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/junctionConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(EXPORT junctionTargets NAMESPACE junction:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/junction)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/junctionConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/junctionConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/junction)
