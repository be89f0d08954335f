cmake_minimum_required(VERSION 3.25)
project(pdamp VERSION 0.1.0 DESCRIPTION "Particle-damper plate impact: reduced modal FEM coupled to DEM"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDAMP_WERROR "Treat compiler warnings as errors" OFF)
option(PDAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PDAMP_BUILD_TESTS "Build the unit and integration tests" ON)
option(PDAMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PDAMP_FUZZ "Build the readers' fuzz targets with libFuzzer (clang; tests/fuzz)" OFF)
set(PDAMP_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz target's test fuzzes, s")
if(PDAMP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "PDAMP_FUZZ needs clang's libFuzzer: configure with the fuzz preset")
    endif()
    # Coverage feedback and the sanitizers in every library the targets call.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
option(PDAMP_WITH_MPI "Run pdamp sweep on MPI ranks when an MPI is found" ON)

# A compiler cache where the machine has one (developers' worktrees share it); never required.
find_program(PDAMP_CCACHE ccache)
if(PDAMP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${PDAMP_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PdampTargets)

# Every dependency comes from Debian's packages (scripts/setup.sh); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
find_package(CHOLMOD REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Optional: without it pdamp sweep runs on one machine's threads and refuses mpirun's ranks.
if(PDAMP_WITH_MPI)
    find_package(MPI COMPONENTS CXX)
endif()

# Modules, bottom to top; each may depend only on those listed before it (docs/design.md, "Layout").
# study, the top one, expands and runs sweeps of cases (pdamp sweep) and may use all the others.
set(PDAMP_MODULES core config mesh fem modal dem plate sim io analysis study)
foreach(module IN LISTS PDAMP_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
        add_subdirectory(src/${module})
    endif()
endforeach()
add_subdirectory(apps/pdamp)

if(PDAMP_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()
add_subdirectory(validation)
if(PDAMP_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(tests/bench)
endif()
