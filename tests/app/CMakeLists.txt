bimanip_add_test(test_cli SOURCES test_cli.cpp test_cube_cli.cpp LIBS bimanip::cube LABELS cli)
add_dependencies(test_cli bimanip_cli)
