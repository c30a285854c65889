bimanip_add_test(test_vision_colours SOURCES test_colour_resolver.cpp single_thread.cpp LIBS bimanip::vision)
bimanip_add_test(test_vision_classifier SOURCES test_sticker_classifier.cpp single_thread.cpp
  LIBS bimanip::vision)
bimanip_add_test(test_vision_cli SOURCES test_vision_cli.cpp LIBS bimanip::vision nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
bimanip_add_test(test_vision_grids SOURCES test_grid_detector.cpp single_thread.cpp LIBS bimanip::vision)
bimanip_add_test(test_vision_localize SOURCES test_cube_localizer.cpp single_thread.cpp LIBS bimanip::vision)
bimanip_add_test(test_vision_localize_slow SOURCES test_cube_localizer_slow.cpp single_thread.cpp
  LIBS bimanip::vision LABELS slow)
bimanip_add_test(test_vision_posed_views SOURCES test_posed_views_reader.cpp single_thread.cpp
  LIBS bimanip::vision bimanip::sim)
bimanip_add_test(test_vision_sampler SOURCES test_sticker_sampler.cpp single_thread.cpp
  LIBS bimanip::vision bimanip::sim)
bimanip_add_test(test_vision_sim_localize SOURCES test_sim_localize.cpp single_thread.cpp
  LIBS bimanip::vision bimanip::sim)
bimanip_add_test(test_vision_sim_localize_slow SOURCES test_sim_localize_slow.cpp single_thread.cpp
  LIBS bimanip::vision bimanip::sim LABELS slow)
bimanip_add_test(test_vision_face_photos SOURCES test_face_reader_photos.cpp single_thread.cpp
  LIBS bimanip::vision)
bimanip_add_test(test_vision_table_finder SOURCES test_table_cube_finder.cpp single_thread.cpp
  LIBS bimanip::vision bimanip::sim)
