# A car braking hard from cruise: the cockpit surges forward and pitches nose-down (the rider
# feels the deceleration as the seat tilting forward), holds, then rebounds. Authored times.
format: vss-ride/1
name: car_braking
description: Car braking, authored times, pitch-down and rebound.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [-0.2, 0, 1.5, 0, 0, 0]
    hold: 1.0
  - pose: [0.15, 0, 1.45, 0, 8, 0]
    t: 2.5
  - pose: [0.25, 0, 1.42, 0, 10, 0]
    t: 3.5
    hold: 1.0
  - pose: [0.1, 0, 1.5, 0, -2, 0]
    t: 6.0
  - pose: [0.0, 0, 1.5, 0, 0, 0]
    t: 7.5
