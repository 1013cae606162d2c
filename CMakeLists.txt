cmake_minimum_required(VERSION 3.18)
project(granular-collapse VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

option(GC_WITH_OPENFOAM "Build the OpenFOAM solver library and its tests" ON)
option(GC_BUILD_TESTS "Build the unit and integration tests" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings for our own code only (OpenFOAM headers come in as SYSTEM).
add_library(gc_warnings INTERFACE)
target_compile_options(gc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wno-unused-parameter)

find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(NLopt REQUIRED)

if(GC_WITH_OPENFOAM)
    include(cmake/OpenFOAM.cmake)
endif()

add_subdirectory(solverlib)
add_subdirectory(tools)

if(GC_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
