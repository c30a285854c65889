# The dynamic test plant (a CellHardware without MuJoCo) and its red-blob cube localizer.
bimanip_layer(plant
  SOURCES
    plant_cell.cpp
  PUBLIC_DEPS bimanip::effector bimanip::robot Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt
)
