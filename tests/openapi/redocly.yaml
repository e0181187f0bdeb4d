# The service's OpenAPI document against Redocly's recommended rules (tests/api/test_openapi_client.py).
extends:
  - recommended
telemetry: off
