# Equestrian riding at a trot: fast small heave and pitch (about 2 Hz) with a slight roll at
# the stride frequency, faded in and out.
format: vss-ride/1
name: equestrian_gait
description: Horse trot, 2 Hz heave and pitch with stride roll.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
  - motion: sine
    duration: 8.0
    amplitude: [0.02, 0, 0.04, 0, 3, 2]
    omega_rad_s: [12.566, 0, 12.566, 0, 12.566, 6.283]
    phase_deg: [90, 0, 0, 0, 45, 0]
    ramp: 1.5
