"""schemathesis hooks (loaded through SCHEMATHESIS_HOOKS by tests/api/test_schemathesis.py)."""

import schemathesis


@schemathesis.check
def no_server_error(ctx, response, case):
    """No 5xx, except the intended answer to saturation: 503 with Retry-After."""
    if response.status_code >= 500 and not (response.status_code == 503 and "retry-after" in {k.lower() for k in response.headers}):
        raise AssertionError(f"{response.status_code} server error")
