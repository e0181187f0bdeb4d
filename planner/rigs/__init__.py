"""Built-in rig files (package data)."""
