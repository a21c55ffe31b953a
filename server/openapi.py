"""Print the app's OpenAPI spec: ``python -m fourrc.server.openapi > openapi/openapi.json``.

The committed openapi/openapi.json must equal this output (tests/server/test_openapi.py)."""

from __future__ import annotations

import json
import sys


def spec() -> dict:
    from fourrc.server.app import create_app

    return create_app(start_services=False).openapi()


def render() -> str:
    return json.dumps(spec(), indent=2, sort_keys=True) + "\n"


if __name__ == "__main__":
    sys.stdout.write(render())
