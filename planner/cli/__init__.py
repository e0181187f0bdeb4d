"""Layer 9, the `vss` command line: it parses, calls the layers below, prints and maps errors to
exit codes (0 ok, 2 bad input, 3 infeasible or failed verification)."""

from .main import build_parser, main

__all__ = ["build_parser", "main"]
