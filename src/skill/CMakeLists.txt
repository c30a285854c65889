bimanip_layer(skill
  SOURCES
    signal.cpp
    guard.cpp
    automaton.cpp
    parameters.cpp
    executor.cpp
    trace.cpp
    compose.cpp
    export.cpp
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt
)
add_subdirectory(library)
