# A roller coaster climbing to a crest: slow lift with the nose up, a pause over the top,
# then a fast nose-down drop and pull-out, timed as fast as allowed.
format: vss-ride/1
name: roller_coaster_crest
description: Roller coaster lift hill, crest and drop.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [-0.3, 0, 1.0, 0, 0, 0]
    hold: 0.5
  - pose: [-0.2, 0, 1.6, 0, -10, 0]
    t: 4.5
  - pose: [0.0, 0, 2.1, 0, -6, 0]
    t: 7.5
    hold: 0.8
  - pose: [0.25, 0, 1.3, 0, 12, 0]
  - pose: [0.3, 0, 1.0, 0, 0, 0]
  - pose: [0.0, 0, 1.5, 0, 0, 0]
    hold: 0.5
