bimanip_add_test(test_common SOURCES test_clock.cpp LIBS bimanip::common)
