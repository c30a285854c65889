# Common settings for every bimanip target: warnings, sanitizers, include paths, export.
include(GNUInstallDirs)
set(BIMANIP_LAYERS "" CACHE INTERNAL "bimanip layer libraries")

function(bimanip_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

if(BIMANIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# bimanip_layer(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Makes the static library bimanip_<name> (alias bimanip::<name>), headers in include/bimanip/<name>/.
function(bimanip_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target bimanip_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(bimanip::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  bimanip_warnings(${target})
  install(TARGETS ${target} EXPORT bimanipTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(BIMANIP_LAYERS ${BIMANIP_LAYERS} ${target} CACHE INTERNAL "bimanip layer libraries")
endfunction()

# bimanip_header_layer(<name> [PUBLIC_DEPS ...])
# Makes the header-only (INTERFACE) library bimanip_<name> (alias bimanip::<name>), headers in
# include/bimanip/<name>/: a layer with no sources still names its dependencies, and the layers
# that include its headers link it.
function(bimanip_header_layer name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS" ${ARGN})
  set(target bimanip_${name})
  add_library(${target} INTERFACE)
  add_library(bimanip::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} INTERFACE cxx_std_20)
  target_link_libraries(${target} INTERFACE ${ARG_PUBLIC_DEPS})
  install(TARGETS ${target} EXPORT bimanipTargets)
  set(BIMANIP_LAYERS ${BIMANIP_LAYERS} ${target} CACHE INTERNAL "bimanip layer libraries")
endfunction()

if(BIMANIP_BUILD_FUZZ)
  # Instrument the libraries too, so the fuzzer sees coverage inside the code under test.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  # Every executable (the CLI too) then needs the sanitizer runtimes at link time.
  add_link_options(-fsanitize=address,undefined)
endif()
