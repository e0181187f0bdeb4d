# The VSS of Williams (DETC2007-34595), section 5, with the verified coordinates of
# PLANNER_NOTES §2. The paper gives geometry and mass only; the inertia and the limits below are
# documented defaults (README "Built-in rig"), overridable per rig file and per ride.
format: vss-rig/1
name: williams2007
description: >-
  Nine-cable VSS of Williams 2007 section 5: ceiling triangle side 4 m at z = 3 m, platform
  triangle side 1 m, floor triangle side 1 m, lower attachment 0.2 m below the platform plane,
  100 kg with the CG at the platform control point.
cables:
  - {anchor_m: [0.0, 2.309401077, 3.0], attachment_m: [0.5, 0.288675135, 0.0]}      # L1 P1-B1
  - {anchor_m: [0.0, 2.309401077, 3.0], attachment_m: [-0.5, 0.288675135, 0.0]}     # L2 P2-B1
  - {anchor_m: [-2.0, -1.154700538, 3.0], attachment_m: [-0.5, 0.288675135, 0.0]}   # L3 P2-B2
  - {anchor_m: [-2.0, -1.154700538, 3.0], attachment_m: [0.0, -0.577350269, 0.0]}   # L4 P3-B2
  - {anchor_m: [2.0, -1.154700538, 3.0], attachment_m: [0.0, -0.577350269, 0.0]}    # L5 P3-B3
  - {anchor_m: [2.0, -1.154700538, 3.0], attachment_m: [0.5, 0.288675135, 0.0]}     # L6 P1-B3
  - {anchor_m: [0.0, 0.577350269, 0.0], attachment_m: [0.0, 0.0, -0.2]}             # L7 P4-B4
  - {anchor_m: [-0.5, -0.288675135, 0.0], attachment_m: [0.0, 0.0, -0.2]}           # L8 P4-B5
  - {anchor_m: [0.5, -0.288675135, 0.0], attachment_m: [0.0, 0.0, -0.2]}            # L9 P4-B6
mass_kg: 100.0
cg_m: [0.0, 0.0, 0.0]
# A 1.0 x 1.0 x 0.8 m cockpit box of 100 kg about its CG: m/12 (b² + c²).
inertia_kg_m2:
  - [13.67, 0.0, 0.0]
  - [0.0, 13.67, 0.0]
  - [0.0, 0.0, 16.67]
gravity_m_s2: 9.81
offload_force_N: 0.0
limits:
  length_min_m: 0.15
  length_max_m: 4.5
  cable_speed_max_m_s: 2.0
  cable_accel_max_m_s2: 8.0
  cable_jerk_max_m_s3: 50.0
  tension_min_N: 20.0
  tension_max_N: 2500.0
home_pose: [0.0, 0.0, 1.5, 0.0, 0.0, 0.0]
