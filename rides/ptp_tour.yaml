# Positioning tour: jerk-limited point-to-point moves (Ruckig) between showcase poses, with
# transitions from and back to the rig's home pose. One move has an authored time.
format: vss-ride/1
name: ptp_tour
description: Jerk-limited PTP moves between poses, starting and ending at home.
rig: williams2007
output_rate_hz: 1000
transitions: {from_home: true, to_home: true}
keyframes:
  - pose: [0.3, 0.0, 1.6, 0, 5, 0]
    hold: 0.5
  - pose: [-0.2, 0.3, 1.8, 15, 0, 5]
    interpolation: ptp
    hold: 0.5
  - pose: [0.0, -0.3, 1.3, -10, -5, 0]
    interpolation: ptp
    t: 6.0
    hold: 0.5
