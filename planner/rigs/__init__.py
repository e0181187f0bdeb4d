"""Layer 5, rig loading and validation: built-in rigs (package data), rig files and documents
to a validated `planner.model.rig.Rig`."""

from .loading import BUILTIN_RIGS, load_rig, rig_from_document, validated_rig

__all__ = ["BUILTIN_RIGS", "load_rig", "rig_from_document", "validated_rig"]
