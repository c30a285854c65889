# libFuzzer targets (clang only): `cmake --preset fuzz && cmake --build --preset fuzz --target fuzzers`.
# The `fuzzers` target builds only the fuzzers and the layers they link, not the whole project.
add_custom_target(fuzzers)
function(bimanip_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers ${name})
endfunction()

bimanip_add_fuzzer(fuzz_facelets SOURCES fuzz_facelets.cpp LIBS bimanip::cube)
bimanip_add_fuzzer(fuzz_moves SOURCES fuzz_moves.cpp LIBS bimanip::cube)
