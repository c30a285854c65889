# The effector/sensor contract of the two-arm cell (CellHardware, Arm, the joint and wrench types):
# header-only; the MuJoCo cell (sim/) and the test plant (plant/) implement it.
bimanip_header_layer(effector PUBLIC_DEPS Eigen3::Eigen)
