"""VSS ride planner: from a ride author's keyframes to a verified nine-cable track (MCAP).

All computation lives here (no web), in layers that import only downward (README
"Architecture"; the contracts are pyproject.toml's [tool.importlinter]):

    base → model → physics → trajectory → verification → rigs → pipeline → export → tools → cli

Public entry points: `planner.rigs.load_rig`, `planner.model.ride.load_ride`,
`planner.pipeline.compile_ride` (ride → `CompiledRide` with its `TrackBundle`),
`planner.export.write_bundle` (→ MCAP file), `planner.verification.verify_bundle`, and the
physics in `planner.physics` (kinematics, statics, distribution, feasibility).
"""

from .base.dispatch import pin as _pin_cpu_dispatch

_pin_cpu_dispatch()  # first, before numpy is imported: the same track bytes on every x86-64 machine

__version__ = "0.12.2"
