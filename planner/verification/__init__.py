"""Layer 4, independent verification of a sampled track: kinematics, Newton–Euler, statics,
rider safety, interference and safe stops recomputed with its own code from the samples and the
rig document alone (the model layer, numpy and scipy only: never the planner's physics or
timing; `lint-imports` holds it to that).
"""
