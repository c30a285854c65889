# The manipulation planner (task/): the motion-time model and the shared workspace. Every key is
# optional (these are the defaults); an unknown key or a bad value is an error naming it.
planner:
  # seconds; joint motions come from the arms' velocity/acceleration limits. The search's model,
  # its gripper and guarded-move times measured on the executed skills (`bimanip bench run`, seeds
  # 1..20, 2026-12-24; the gripper and a Turn 2026-12-24, seed 401: Release opens in 0.48 s;
  # a quarter turn 2.06 s; 2026-12-25, seed 1, with Reach's and the retreat's accelerations and
  # the faster insertion: Reach's transit, look and approach and Grasp's insertion 1.86 s, the
  # retreat 0.39 s). Like the MP, it counts a carry's concurrent Reach as overlapped (the MP runs
  # the route during the carry where the two paths keep clear: 27 of 33 on seed 1).
  times:
    gripper_open_s: 0.48
    gripper_close_s: 0.82     # includes the force-controlled squeeze
    approach_s: 1.86          # transit, look with the eye camera, guarded approach, insertion
    retract_s: 0.39           # out along the approach line after opening
    slide_s: 0.4              # shift one layer along the axis with the jaws open
    turn_overhead_s: 0.56     # compliant start and stop of a face turn
    turn_speed_scale: 0.5     # fraction of the wrist's limits used while turning (closed chain)
  # The executed plan's estimate (task::estimate_execution): each step's joint motion through its
  # via-points by the arm's trajectory generator, plus these, each skill's other parts as measured
  # (seed 1's time by skill less the motions, checked over seeds 1..20 by `bimanip bench run`).
  execution_times:
    reach_s: 0.86             # open, transit (from the route's end at the look pose), look with the eye camera, align, approach
    grasp_s: 1.01             # insert, close (fast to 5 mm above the cube), squeeze (0.1 s, to 95% of the grip force)
    release_s: 0.64           # open compliant (fast: the other hand holds the cube), retreat
    turn_s: 1.78              # a quarter turn: rotate torque-limited (damping 1.0), ease the jaws (0.12 rad short), settle, grip
    post_lift_s: 1.66         # a turn on the post about a horizontal axis: the cube lifted off it (0.80 s) and set down (0.86 s)
    transfer_s: 0.0
    joint_speed_scale: 1.0    # the controller's (control::ArmControllerConfig)
  cube_positions:             # where the holder may put the cube (offsets in m from the cell's cube home)
    - [0.0, 0.0, 0.0]         # home: axis-aligned, the arms reach only the axis between them (R-L here);
                              # on its post (supported): only the f1 arm turns there, a whole-cube turn would drag it
    # The turning site: the cube's body diagonal along the line between the arms (rpy: the
    # rotation that maps the cube's R-B-U corner direction onto world +x, then 30 degrees of roll
    # about it), 12 cm above home: the roll and height where a scan (without the pre-grasp check)
    # found every orientation usable. Every face then has a normal at 54.7 degrees from that line
    # on each arm's side, so both arms reach all three axes; with the 6 cm pre-grasp poses checked
    # each face turns there in 8 of the 24 orientations, home in 8 others (tests check it).
    - {offset: [0.0, 0.0, 0.12], rpy_deg: [0.0, 45.0, -35.264390], turns: true}
  start_orientation: -1       # the cube's orientation at home before the first grasp (0..23; -1 any)
  pre_grasp_offset: 0.06      # m; the run approaches and retracts from this far back: grasps whose pose there is out of reach are not used
