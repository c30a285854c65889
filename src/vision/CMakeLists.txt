find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
bimanip_layer(vision
  SOURCES
    colour_resolver.cpp
    sticker_colour_file.cpp
    sticker_classifier.cpp
    camera_config.cpp
    cube_geometry.cpp
    cube_localizer.cpp
    cube_renderer.cpp
    face_grid.cpp
    face_reader.cpp
    grid_detector.cpp
    image_conversion.cpp
    posed_views_reader.cpp
    sticker_sampler.cpp
    table_cube_finder.cpp
  PUBLIC_DEPS bimanip::effector bimanip::cube Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp fmt::fmt
)
