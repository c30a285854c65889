# The bimanip cell: two 6R arms after the IRp-6 of the paper, bases 2.1 m apart facing each
# other, a 57 mm cube handled between them. Kinematics (robot/) and the MJCF (sim/) are both made
# from this file. Joints are URDF-style: origin of the joint frame in the previous joint's frame
# at q = 0, rotation axis in the joint's own frame. Geometry and conventions: docs/architecture.md.
units: {length: m, angle: deg}   # lengths always metres; angles here in degrees (default: rad)

cube:
  size: 0.057
  home: {xyz: [0.0, 0.0, 1.20], rpy: [0, 0, 0]}   # T_world_cube where it is handled

arms:
  - name: arm1
    base: {xyz: [-1.05, 0.0, 0.0], rpy: [0, 0, 0]}   # T_world_base, x towards the other arm
    joints: &irp6_joints
      - name: joint1            # column, vertical
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        axis: [0, 0, 1]
        limits: {lower: -170, upper: 170, velocity: 90, acceleration: 180, effort: 300}
        link: {mass: 40.0, com: [0, 0, 0.5], inertia: [4.0, 4.0, 0.4], radius: 0.15}
      - name: joint2            # shoulder: lower arm tilt from vertical, + leans forward
        origin: {xyz: [0, 0, 0.95], rpy: [0, 0, 0]}
        axis: [0, 1, 0]
        limits: {lower: -40, upper: 40, velocity: 60, acceleration: 120, effort: 400}
        link: {mass: 18.0, com: [0, 0, 0.23], inertia: [0.35, 0.35, 0.05], radius: 0.07}
      - name: joint3            # elbow: forearm (horizontal at 0), + lowers it
        origin: {xyz: [0, 0, 0.455], rpy: [0, 0, 0]}
        axis: [0, 1, 0]
        limits: {lower: -60, upper: 85, velocity: 60, acceleration: 120, effort: 250}
        link: {mass: 14.0, com: [0.3, 0, 0], inertia: [0.03, 0.55, 0.55], radius: 0.06}
      - name: joint4            # wrist pitch, at the wrist centre
        origin: {xyz: [0.67, 0, 0], rpy: [0, 0, 0]}
        axis: [0, 1, 0]
        limits: {lower: -90, upper: 92, velocity: 120, acceleration: 240, effort: 60}
        link: {mass: 3.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01], radius: 0.05}
      - name: joint5            # wrist yaw, same centre
        origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
        axis: [0, 0, 1]
        limits: {lower: -120, upper: 120, velocity: 120, acceleration: 240, effort: 40}
        link: {mass: 2.5, com: [0.1, 0, 0], inertia: [0.005, 0.012, 0.012], radius: 0.05}
      - name: joint6            # gripper roll about the approach axis; the face-turning joint
        origin: {xyz: [0.19, 0, 0], rpy: [0, 90, 0]}
        axis: [0, 0, 1]
        limits: {lower: -165, upper: 167.9, velocity: 180, acceleration: 360, effort: 20}
        link: {mass: 3.0, com: [0, 0, 0.12], inertia: [0.02, 0.02, 0.006], radius: 0.045}
    flange: &irp6_flange        # transforms from the flange (joint6 frame) to the end-effector
      sensor: {xyz: [0, 0, 0.03], rpy: [0, 0, 0]}       # wrist F/T sensor F_s
      tool: {xyz: [0, 0, 0.25], rpy: [0, 0, 0]}         # jaw centre F_e: z approach, y closing
      camera: {xyz: [0.07, 0, 0.10], rpy: [0, 0, 0]}    # eye-in-hand F_c, optical axis along z
    gripper: &irp6_gripper
      min_width: 0.053
      max_width: 0.11           # opens 15 mm wider than the cube's face diagonal (80.6 mm)
      max_force: 60.0
      jaw_depth: 0.03
      groove_face: 0.014        # each jaw a 90-degree V-groove taking a cube edge; face width from the apex
      mass: 1.4                 # below the F/T sensor: housing 1.2 kg and two 0.1 kg jaws
      com: [0, 0, 0.124]        # its centre of mass in the sensor frame (housing halfway, jaws at the tool)
  - name: arm2
    base: {xyz: [1.05, 0.0, 0.0], rpy: [0, 0, 180]}
    joints: *irp6_joints
    flange: *irp6_flange
    gripper: *irp6_gripper
