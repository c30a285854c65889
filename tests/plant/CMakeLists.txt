bimanip_add_test(test_plant SOURCES test_plant_cell.cpp LIBS bimanip::plant)
