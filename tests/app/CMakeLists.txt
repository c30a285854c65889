bimanip_add_test(test_cli SOURCES test_cli.cpp test_cube_cli.cpp test_solve_cli.cpp test_robot_cli.cpp LIBS bimanip::cube nlohmann_json::nlohmann_json yaml-cpp LABELS cli RUNS_CLI)
bimanip_add_test(test_campaign SOURCES test_campaign.cpp test_run_bench.cpp LIBS bimanip_campaign)
bimanip_add_test(test_campaign_cli SOURCES test_campaign_cli.cpp
  LIBS nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
bimanip_add_test(test_cube_view_reader SOURCES test_cube_view_reader.cpp
  LIBS bimanip_cube_view_reader bimanip::sim bimanip::cube LABELS heavy)

# The replay page of `bimanip view` in headless Chromium (Debian's, driven by playwright-core from
# web/'s npm packages): only where the page is built (BIMANIP_BUILD_WEB, web/node_modules).
if(TARGET bimanip_web)
  add_test(NAME view_page_browser
    COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/view_page_test.mjs --bimanip $<TARGET_FILE:bimanip_cli>
      --web ${PROJECT_SOURCE_DIR}/web --work ${CMAKE_CURRENT_BINARY_DIR}/view-page)
  set_tests_properties(view_page_browser PROPERTIES LABELS browser TIMEOUT 180)
endif()
# ffmpeg, gnuplot and the progress line (scripts/setup installs the programs).
bimanip_add_test(test_app_tools
  SOURCES test_child_process.cpp test_video_encoder.cpp test_gnuplot.cpp test_run_summary_plot.cpp
    test_run_progress.cpp
  LIBS bimanip_app_tools bimanip::agents nlohmann_json::nlohmann_json)
bimanip_add_test(test_run_video_cli SOURCES test_run_video_cli.cpp
  LIBS nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
# The MP's transit check on the planning scene (MuJoCo's collision detection, OMPL).
bimanip_add_test(test_transit_check SOURCES test_transit_check.cpp
  LIBS bimanip_transit_check bimanip::agents bimanip::sim bimanip::task bimanip::cube)
