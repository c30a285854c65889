# The skill library (Localize, Reach, Grasp, Turn, Release, Move, Lift) over the control programs; the
# engine (bimanip::skill) itself knows nothing of arms or cubes.
bimanip_layer(skill_library
  SOURCES
    cell_io.cpp
    cube_localizer.cpp
    localize.cpp
    reach.cpp
    grasp.cpp
    turn.cpp
    release.cpp
    move.cpp
    lift.cpp
    joint_path.cpp
    jaw_setting.cpp
    reach_look.cpp
    skill_library.cpp
    grasp_insertion.cpp
    face_turn.cpp
  PUBLIC_DEPS bimanip::effector bimanip::skill bimanip::control
  PRIVATE_DEPS fmt::fmt
)
