# Helpers every layer may use (clocks): no dependency but the C++ and POSIX libraries.
bimanip_layer(common
  SOURCES
    clock.cpp
)
