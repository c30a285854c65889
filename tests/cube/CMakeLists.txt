bimanip_add_test(test_cube SOURCES test_cubie_cube.cpp LIBS bimanip::cube)
