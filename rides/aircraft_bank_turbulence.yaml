# An aircraft rolls into a banked turn, flies through light turbulence (small heave, roll and
# pitch sines at incommensurate frequencies), and rolls out.
format: vss-ride/1
name: aircraft_bank_turbulence
description: Aircraft bank into a turn, turbulence, roll-out.
rig: williams2007
output_rate_hz: 1000
keyframes:
  - pose: [0, 0, 1.6, 0, 0, 0]
  - pose: [0, -0.1, 1.6, 5, 2, 15]
    stop: true
  - motion: sine
    duration: 6.0
    amplitude: [0, 0, 0.06, 0, 2.5, 3.0]
    omega_rad_s: [0, 0, 7.0, 0, 5.3, 4.1]
    phase_deg: [0, 0, 0, 0, 30, 70]
    ramp: 1.0
  - pose: [0, 0, 1.6, 0, 0, 0]
