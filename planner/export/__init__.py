"""Layer 7, export: the verified track as MCAP (ros2 profile, the interface to hardware), ROS 2
message codecs, the bulk deterministic writer, and reading a track back."""

from .track_file import export_compiled, read_track_mcap, track_mcap_bytes, verify_mcap, write_atomic

__all__ = ["export_compiled", "read_track_mcap", "track_mcap_bytes", "verify_mcap", "write_atomic"]
