# The manipulation planner (task/): the motion-time model and the shared workspace. Every key is
# optional (these are the defaults); an unknown key or a bad value is an error naming it.
planner:
  times:                      # seconds; joint motions come from the arms' velocity/acceleration limits
    gripper_open_s: 0.4
    gripper_close_s: 0.6      # includes the force-controlled squeeze
    approach_s: 0.8           # guarded move along the approach line to contact
    retract_s: 0.5            # out along the approach line after opening
    slide_s: 0.4              # shift one layer along the axis with the jaws open
    turn_overhead_s: 0.5      # compliant start and stop of a face turn
    turn_speed_scale: 0.5     # fraction of the wrist's limits used while turning (closed chain)
  cube_positions:             # where the holder may put the cube: offsets (m) from the cell's cube home
    - [0.0, 0.0, 0.0]         # home: both arms reach it from their own side (turns happen here)
    - [-0.15, 0.0, -0.3]      # near and below arm1: arm1 can also grasp from above (hand-over station)
    - [0.15, 0.0, -0.3]       # the same for arm2
    - [-0.15, -0.2, 0.0]      # arm1 can also grasp from the +y side
    - [0.15, 0.2, 0.0]        # arm2 can also grasp from the -y side
  start_orientation: -1       # the cube's orientation at home before the first grasp (0..23; -1 any)
