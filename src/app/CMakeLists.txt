# The fault campaign's bookkeeping, apart from the command, so that its tests link it alone.
add_library(bimanip_campaign STATIC campaign.cpp run_bench.cpp)
target_include_directories(bimanip_campaign PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_campaign PUBLIC bimanip::sim nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
bimanip_warnings(bimanip_campaign)

# The run's colour reading (the VSP's views resolved together), apart so that its test links it.
add_library(bimanip_cube_view_reader STATIC cube_view_reader.cpp ppm_image.cpp)
target_include_directories(bimanip_cube_view_reader PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_cube_view_reader PUBLIC bimanip::agents bimanip::vision PRIVATE fmt::fmt)
bimanip_warnings(bimanip_cube_view_reader)

# The MP's transit check on the cell's planning scene, apart so that its test links it alone.
add_library(bimanip_transit_check STATIC transit_check.cpp)
target_include_directories(bimanip_transit_check PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_transit_check PUBLIC bimanip::agents bimanip::planning PRIVATE fmt::fmt)
bimanip_warnings(bimanip_transit_check)

# What the command shows of a run besides its files (the programs it drives, ffmpeg and gnuplot,
# what it draws with them, the progress line), apart so that their tests link them alone.
add_library(bimanip_app_tools STATIC child_process.cpp video_encoder.cpp gnuplot.cpp
  run_summary_plot.cpp status_line.cpp run_progress.cpp)
target_include_directories(bimanip_app_tools PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_app_tools PUBLIC nlohmann_json::nlohmann_json PRIVATE bimanip::agents fmt::fmt)
bimanip_warnings(bimanip_app_tools)

# The `bimanip` command. Each layer contributes its sub-commands in <layer>_commands.cpp.
# One source and one library per line, so that branches adding a layer merge cleanly.
add_executable(bimanip_cli
  main.cpp
  cube_commands.cpp
  solve_commands.cpp
  plan_commands.cpp
  run_command.cpp
  sim_run.cpp
  run_recording.cpp
  run_video.cpp
  sticker_grid_localizer.cpp
  sim_config_loading.cpp
  pick_up_setup.cpp
  skill_commands.cpp
  robot_commands.cpp
  sim_commands.cpp
  closed_chain_bench.cpp
  vision_commands.cpp
  campaign_command.cpp
  campaign_runner.cpp
  run_bench_command.cpp
  planning_commands.cpp
  view_command.cpp
)
# CLI11 2.1 is header-only with no precompiled mode: every source that includes it compiles all of
# its parser again (6 s at -O0, 11.6 s at -O3 for a one-option program). One unity source for the
# command's files compiles it once.
set_target_properties(bimanip_cli PROPERTIES OUTPUT_NAME bimanip UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_include_directories(bimanip_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bimanip_cli PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_link_libraries(bimanip_cli PRIVATE bimanip::common)
target_link_libraries(bimanip_cli PRIVATE bimanip::effector)
target_link_libraries(bimanip_cli PRIVATE bimanip::cube)
target_link_libraries(bimanip_cli PRIVATE bimanip::robot)
target_link_libraries(bimanip_cli PRIVATE bimanip_bench_kinematics)
target_link_libraries(bimanip_cli PRIVATE bimanip::skill_library bimanip::plant)
target_link_libraries(bimanip_cli PRIVATE bimanip::task fmt::fmt)
target_link_libraries(bimanip_cli PRIVATE bimanip::sim)
target_link_libraries(bimanip_cli PRIVATE bimanip_cube_view_reader)
target_link_libraries(bimanip_cli PRIVATE bimanip::planning)
target_link_libraries(bimanip_cli PRIVATE bimanip::vision)
target_link_libraries(bimanip_cli PRIVATE bimanip::agents)
target_link_libraries(bimanip_cli PRIVATE bimanip_campaign)
target_link_libraries(bimanip_cli PRIVATE PkgConfig::HTTPLIB)
if(TARGET bimanip_web)  # `bimanip view` serves the page: built with the command
  add_dependencies(bimanip_cli bimanip_web)
endif()
target_link_libraries(bimanip_cli PRIVATE bimanip_app_tools)
target_link_libraries(bimanip_cli PRIVATE bimanip_transit_check)
bimanip_warnings(bimanip_cli)
# Under the sanitizers the CLI's sources (CLI11-heavy) compile 2.5x slower at -O1 than at -O0
# (g++: 49 s against 20 s for plan_commands.cpp), and the CLI tests spend their time in the
# layers, which keep the preset's -O1.
if(BIMANIP_SANITIZE)
  target_compile_options(bimanip_cli PRIVATE -O0)
endif()
install(TARGETS bimanip_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
