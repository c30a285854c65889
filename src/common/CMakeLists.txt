# Helpers every layer may use (clocks, default config files): no dependency but the C++ and
# POSIX libraries.
include(GNUInstallDirs)
bimanip_layer(common
  SOURCES
    clock.cpp
    config_file.cpp
)
target_compile_definitions(bimanip_common PRIVATE
  BIMANIP_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  BIMANIP_INSTALLED_CONFIG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/bimanip/config")
