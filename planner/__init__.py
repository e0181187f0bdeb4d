"""VSS ride planner: rig model, kinematics, statics, timing, verification and export.

All computation lives here (no web). Public entry points:
`planner.rig.load_rig`, `planner.kinematics`, `planner.statics`, `planner.feasibility`, and
`planner.pipeline.compile_ride` (ride → verified track).
"""

__version__ = "0.4.0"
