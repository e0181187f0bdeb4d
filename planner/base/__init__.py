"""Layer 0, the foundation: errors, units and tolerances, documents, threading helpers.

Imports nothing else of the planner.
"""
