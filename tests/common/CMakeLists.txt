bimanip_add_test(test_common SOURCES test_clock.cpp test_config_file.cpp LIBS bimanip::common)
