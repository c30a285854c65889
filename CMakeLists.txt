cmake_minimum_required(VERSION 3.25)
project(bimanip VERSION 0.1.0 DESCRIPTION "Skill-based bimanual manipulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A compiler cache, when installed, makes rebuilds of unchanged sources (CI, presets) cheap.
find_program(BIMANIP_CCACHE ccache)
if(BIMANIP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${BIMANIP_CCACHE})
endif()

option(BIMANIP_BUILD_TESTS "Build the unit and integration tests" ON)
option(BIMANIP_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(BIMANIP_BUILD_EXAMPLES "Build the examples in examples/" ON)
option(BIMANIP_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(BIMANIP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BimanipTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# cpp-httplib (`bimanip view`'s server): Debian ships it compiled, found by pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)

# Layers, bottom first: each may link only to the ones above it in this list.
add_subdirectory(src/common)
add_subdirectory(src/effector)  # header-only
add_subdirectory(src/cube)
add_subdirectory(src/robot)
add_subdirectory(src/control)
add_subdirectory(src/plant)
add_subdirectory(src/skill)
add_subdirectory(bench/kinematics)  # KDL baseline, linked into `bimanip bench kinematics`
add_subdirectory(src/task)
add_subdirectory(src/agents)
add_subdirectory(src/sim)
add_subdirectory(src/planning)
add_subdirectory(src/vision)
add_subdirectory(web)  # the replay page, before the command that serves it
add_subdirectory(src/app)

add_library(bimanip INTERFACE)
add_library(bimanip::bimanip ALIAS bimanip)
target_link_libraries(bimanip INTERFACE ${BIMANIP_LAYERS})
install(TARGETS bimanip EXPORT bimanipTargets)

if(BIMANIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIMANIP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BIMANIP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BIMANIP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(BimanipInstall)
