bimanip_add_test(test_cube
  SOURCES
    test_cube_error.cpp
    test_cubie_cube.cpp
    test_facelet_cube.cpp
    test_move.cpp
    test_random_cube.cpp
    allocation_counter.cpp
  LIBS bimanip::cube)
