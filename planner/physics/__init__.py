"""Layer 2, the physics of the rig: transforms, kinematics (IK, FK, structure matrix), statics
and dynamics, tension distribution and exact wrench feasibility. Pure batch functions of a
`planner.model.rig.Rig` and numpy arrays.
"""
