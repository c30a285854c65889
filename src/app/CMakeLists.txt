# The `bimanip` command. Each layer contributes its sub-commands in <layer>_commands.cpp.
add_executable(bimanip_cli
  main.cpp
  cube_commands.cpp
  vision_commands.cpp
)
set_target_properties(bimanip_cli PROPERTIES OUTPUT_NAME bimanip)
target_include_directories(bimanip_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_cli PRIVATE bimanip::cube bimanip::vision CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
bimanip_warnings(bimanip_cli)
install(TARGETS bimanip_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
