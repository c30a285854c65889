find_package(GTest REQUIRED)
include(GoogleTest)

# bimanip_add_test(<name> SOURCES ... LIBS ... [LABELS ...] [RUNS_CLI])
# One GoogleTest executable; each TEST becomes a CTest test carrying LABELS (default: unit).
function(bimanip_add_test name)
  cmake_parse_arguments(ARG "RUNS_CLI" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # The sanitizer run skips these labels (CMakePresets.json, test preset asan): do not build them.
  if(BIMANIP_SANITIZE AND ARG_LABELS MATCHES "slow|bench|heavy")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  if(ARG_RUNS_CLI)  # runs build/bin/bimanip: built first
    add_dependencies(${name} bimanip_cli)
  endif()
  target_compile_definitions(${name} PRIVATE
    BIMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BIMANIP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"  # real data the tests carry, with its licence
    BIMANIP_CLI="$<TARGET_FILE:bimanip_cli>")
  bimanip_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common)
add_subdirectory(cube)
add_subdirectory(robot)
add_subdirectory(control)
add_subdirectory(plant)
add_subdirectory(skill)
add_subdirectory(task)
add_subdirectory(agents)
add_subdirectory(planning)
add_subdirectory(vision)
add_subdirectory(app)
add_subdirectory(sim)
