bimanip_layer(cube
  SOURCES
    cubie_cube.cpp
)
