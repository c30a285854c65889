bimanip_layer(cube
  SOURCES
    cube_error.cpp
    cubie_cube.cpp
    facelet_cube.cpp
    move.cpp
    random_cube.cpp
)
