bimanip_add_test(test_cube
  SOURCES
    test_cube_error.cpp
    test_cubie_cube.cpp
    test_facelet_cube.cpp
    test_move.cpp
    test_random_cube.cpp
    allocation_counter.cpp
    test_coordinates.cpp
    test_symmetry.cpp
    test_axis_view.cpp
    test_pruning_tables.cpp
    test_table_cache.cpp
    test_two_phase_solver.cpp
    test_optimal_solver.cpp
    test_optimal_table.cpp
  LIBS bimanip::cube)
bimanip_add_test(test_cube_slow SOURCES test_solvers_slow.cpp test_optimal_table_slow.cpp LIBS bimanip::cube LABELS slow)
# The exact-table search on a 70 MB table built in seconds: release only (label heavy).
bimanip_add_test(test_cube_exact_table SOURCES test_optimal_exact_table.cpp LIBS bimanip::cube
  LABELS heavy)
