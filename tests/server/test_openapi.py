"""openapi/openapi.json is generated from the app and committed; it must not go stale."""

from __future__ import annotations

import json

from support import ROOT

from fourrc.server.openapi import render


def test_committed_spec_is_current():
    committed = (ROOT / "openapi" / "openapi.json").read_text()
    assert committed == render(), "openapi/openapi.json is stale: run `make openapi` and commit it"


def test_spec_documents_errors_and_msgpack():
    spec = json.loads(render())
    query = spec["paths"]["/query"]["get"]["responses"]
    assert {"404", "409", "410", "422", "503"} <= set(query)
    assert "application/msgpack" in query["200"]["content"]
    upload = spec["paths"]["/videos"]["post"]
    assert {"400", "413", "415", "422"} <= set(upload["responses"])
    assert "multipart/form-data" in upload["requestBody"]["content"]
