# Each example builds and runs in CI as a CTest test labelled "example".
function(bimanip_add_example name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  bimanip_warnings(${name})
  if(BIMANIP_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name} ${ARG_ARGS})
    set_tests_properties(example.${name} PROPERTIES LABELS example)
  endif()
endfunction()

bimanip_add_example(cube_group_order SOURCES cube_group_order.cpp LIBS bimanip::cube)
bimanip_add_example(cube_apply_moves SOURCES cube_apply_moves.cpp LIBS bimanip::cube)

bimanip_add_example(two_arm_turn SOURCES two_arm_turn.cpp LIBS bimanip::effector bimanip::skill_library bimanip::plant)
