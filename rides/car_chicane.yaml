# A car through a left-right chicane: lateral sway with body roll into each turn and a little
# yaw, timed as fast as the machine allows between the entry and exit stops.
format: vss-ride/1
name: car_chicane
description: Car chicane, lateral sway with roll and yaw, time-optimal.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.4, 0, 0, 0]
    hold: 0.5
  - pose: [0.05, 0.25, 1.4, 8, 0, -6]
  - pose: [0.10, -0.25, 1.4, -8, 0, 6]
  - pose: [0.15, 0.20, 1.4, 6, 0, -5]
  - pose: [0.0, 0.0, 1.4, 0, 0, 0]
    hold: 0.5
