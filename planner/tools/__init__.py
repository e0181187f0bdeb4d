"""Layer 8, tools over the layers below: snapshot analysis (IK, FK, tensions, feasibility of one
pose), workspace maps and plots."""
