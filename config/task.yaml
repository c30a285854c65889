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
  cube_positions:             # where the holder may put the cube (offsets in m from the cell's cube home)
    - [0.0, 0.0, 0.0]         # home: axis-aligned, the arms reach only the axis between them (R-L here)
    # The turning site: the cube's body diagonal along the line between the arms (rpy: the
    # rotation that maps the cube's R-B-U corner direction onto world +x, then 30 degrees of roll
    # about it), 12 cm above home: the roll and height where a scan found every orientation usable. Every face then has a normal at 54.7 degrees
    # from that line on each arm's side, so both arms reach all three axes in all 24 orientations
    # and a change of axis needs no transfer (`bimanip plan` prints the grasps; tests check it).
    - {offset: [0.0, 0.0, 0.12], rpy_deg: [0.0, 45.0, -35.264390], turns: true}
  start_orientation: -1       # the cube's orientation at home before the first grasp (0..23; -1 any)
