"""Layer 7, export: the verified track bundle as MCAP (ros2 profile, the interface to hardware),
ROS 2 message codecs, the bulk deterministic writer, and reading a bundle back."""

from .track_file import bundle_mcap_bytes, read_bundle, verify_mcap, write_atomic, write_bundle

__all__ = ["bundle_mcap_bytes", "read_bundle", "verify_mcap", "write_atomic", "write_bundle"]
