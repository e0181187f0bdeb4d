# Equestrian riding at a trot: small heave and pitch at 1.6 Hz with a slight roll at the stride
# frequency, faded in and out. (At 2 Hz a 4 cm heave alone needs 80 m/s³ of cable jerk.)
format: vss-ride/1
name: equestrian_gait
description: Horse trot, 1.6 Hz heave and pitch with stride roll.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
  - motion: sine
    duration: 8.0
    amplitude: [0.02, 0, 0.03, 0, 2.5, 2]
    omega_rad_s: [10.053, 0, 10.053, 0, 10.053, 5.027]
    phase_deg: [90, 0, 0, 0, 45, 0]
    ramp: 1.5
