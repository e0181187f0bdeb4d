# A sailboat in a long swell: slow heave with roll and pitch lagging it, then a calm hold.
format: vss-ride/1
name: sailboat_swell
description: Sailboat swell, heave with lagging roll and pitch (0.1-0.2 Hz).
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
  - motion: sine
    duration: 20.0
    amplitude: [0.05, 0, 0.35, 3, 5, 8]
    omega_rad_s: [0.6, 0, 0.9, 0.45, 0.9, 0.7]
    phase_deg: [0, 0, 0, 0, 60, 100]
    ramp: 3.0
  - pose: [0, 0, 1.5, 0, 0, 0]
    hold: 1.0
