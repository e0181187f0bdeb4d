# Williams 2007, section 5.3: z sine of 1 m at 1 rad/s and alpha sine of 30 deg at 2 rad/s for
# 10 s about (0, 0, 1.5 m, 0, 0, 0). The 1 s fade-in and fade-out make the track start and end
# at rest (the paper's raw sines start moving at 1 m/s).
format: vss-ride/1
name: paper_5_3_sine
description: Paper section 5.3 trajectory example (z and alpha sines), faded in and out.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
  - motion: sine
    duration: 10.0
    amplitude: [0, 0, 1.0, 30, 0, 0]     # x y z [m], alpha beta gamma [deg]
    omega_rad_s: [0, 0, 1.0, 2.0, 0, 0]
    phase_deg: [0, 0, 0, 0, 0, 0]
    ramp: 1.0
