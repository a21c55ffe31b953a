"""Fuzzing (issue 7, item 4): schemathesis against the live server's own OpenAPI spec.

A real uvicorn server (embedded store and worker, API keys on) with one encoded video; every
documented operation gets a bounded number of generated requests (FOURRC_TEST_FUZZ_EXAMPLES,
default 25) with a valid key, and half of the requests that name a video name the real one, so
the query, tracks and cameras paths run on real latents, not only on 404s.  Every answer must be
documented: no 5xx, status, content type, headers and body as the spec says.
"""

from __future__ import annotations

import os

import pytest
import schemathesis
from hardening_support import client, make_key, upload, wait_status
from hypothesis import HealthCheck, settings
from live_server import LiveServer
from schemathesis import GenerationMode
from schemathesis.core.parameters import ParameterLocation
from schemathesis.specs.openapi.checks import positive_data_acceptance

from fourrc.server.openapi import spec

EXAMPLES = int(os.environ.get("FOURRC_TEST_FUZZ_EXAMPLES", 25))
# The upload body is documented as video/*; schemathesis generates it as raw bytes.
schemathesis.serializer.alias(["video/*"], "application/octet-stream")


@pytest.fixture(scope="module")
def fuzz_server(tmp_path_factory, short_video):
    key, line = make_key("fuzz")
    # small limits, so that generated bodies reach them; a high query rate, so that the
    # generated requests are not all 429
    env = {
        "FOURRC_API_KEYS": line,
        "FOURRC_MAX_UPLOAD_BYTES": "300000",
        "FOURRC_QUERY_RATE_PER_S": "1000",
        "FOURRC_QUERY_BURST": "1000",
        "FOURRC_MAX_TRACK_POINTS": "64",
        "FOURRC_MAX_BATCH_PAIRS": "8",
    }
    with LiveServer(tmp_path_factory.mktemp("fuzz"), env=env) as server:
        with client(server.url, key) as http:
            vid = upload(http, short_video).json()["id"]
            wait_status(http, vid)
        yield server, key, vid


# The app's spec, loaded at collection (schemathesis' lazy fixture loader does not run on this
# pytest); the live server must serve exactly this document (checked below), and the committed
# openapi/openapi.json equals it too (tests/server/test_openapi.py).
schema = schemathesis.openapi.from_dict(spec())


def test_the_live_server_serves_the_spec_that_is_fuzzed(fuzz_server):
    server, _, _ = fuzz_server
    with client(server.url) as http:
        assert http.get("/openapi.json").json() == spec()


@schema.parametrize()
@settings(max_examples=EXAMPLES, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
def test_every_answer_is_documented(case, fuzz_server):
    server, key, vid = fuzz_server
    positive = case.meta is None or case.meta.generation.mode == GenerationMode.POSITIVE
    real = positive and hash((case.method, case.formatted_path, repr(case.query), repr(case.body))) % 2 == 0
    if real and case.method != "DELETE":  # keep the real video for the other examples
        if case.path_parameters and "video_id" in case.path_parameters:
            case.path_parameters["video_id"] = vid
        if isinstance(case.query, dict) and "video_id" in case.query:
            case.query["video_id"] = vid
        if isinstance(case.body, dict) and "video_id" in case.body:
            case.body["video_id"] = vid
    # A case whose headers are the invalid part (e.g. the Authorization header left out) is sent
    # as generated: it must be refused (401).  Every other case carries the valid key.
    header_info = case.meta.components.get(ParameterLocation.HEADER) if case.meta is not None else None
    bad_headers = header_info is not None and header_info.mode == GenerationMode.NEGATIVE
    headers = {} if bad_headers else {"Authorization": f"Bearer {key}"}
    # Every check but positive_data_acceptance: a schema-valid request may still be refused with
    # its documented 4xx for reasons a schema cannot state (stride and fps together, a target
    # frame outside the video, bytes that are no video).  Schema-invalid requests must be refused.
    case.call_and_validate(base_url=server.url, headers=headers, timeout=60, excluded_checks=[positive_data_acceptance])
