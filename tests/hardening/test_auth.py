"""API keys and tenants (issue 7, item 1) against real processes: an API replica and a worker on
a real Redis, keys made with `fourrc keys`, two tenants over HTTP.

One tenant can neither read, list, delete nor detect another tenant's video: every way of
asking about it answers exactly as for an id that never existed."""

from __future__ import annotations

import json

import pytest
from hardening_support import Deployment, assert_error, client, make_key, msgpack_arrays, upload, wait_status

from fourrc.server.auth import KeyConfigError, KeyRing, hash_key
from fourrc.server.openapi import spec

pytestmark = pytest.mark.redis


# -- the key ring ------------------------------------------------------------------------------
def test_key_ring_accepts_hashes_and_plain_keys_and_refuses_bad_config(tmp_path):
    key_a, line_a = make_key("acme")
    keys_file = tmp_path / "keys"
    keys_file.write_text(f"# tenants\n{line_a}  # acme's key\n\n")
    ring = KeyRing.from_settings("globex:a-plain-key-of-20-chars", keys_file)
    assert ring.tenant_for(key_a) == "acme"
    assert ring.tenant_for("a-plain-key-of-20-chars") == "globex"
    assert ring.tenant_for(key_a + "x") is None and ring.tenant_for("") is None
    assert hash_key(key_a) in line_a and key_a not in line_a  # the file holds the hash only
    assert KeyRing.from_settings(None, None) is None  # open server
    for bad in (
        "no-colon",
        "acme:short",
        "bad tenant:a-plain-key-of-20-chars",
        "acme:sha256:abc",
        f"acme:{key_a},other:{key_a}",
    ):
        with pytest.raises(KeyConfigError):
            KeyRing.from_settings(bad, None)
    with pytest.raises(KeyConfigError):
        KeyRing.from_settings(None, tmp_path / "missing")


# -- two tenants over HTTP ---------------------------------------------------------------------
@pytest.fixture(scope="module")
def tenants(tmp_path_factory, redis_url):
    tmp = tmp_path_factory.mktemp("tenants")
    (key_a, line_a), (key_b, line_b) = make_key("acme"), make_key("globex")
    keys_file = tmp / "api-keys"
    keys_file.write_text(f"{line_a}\n{line_b}\n")
    d = Deployment(tmp, redis_url, env={"FOURRC_API_KEYS_FILE": str(keys_file), "FOURRC_METRICS_TENANTS": "acme"})
    try:
        d.start()
        d.worker("w1").wait_started()
        yield d, key_a, key_b
    finally:
        d.stop()


def operations():
    """Every documented (method, path) but the health probes, with path parameters filled in."""
    for path, item in spec()["paths"].items():
        for method in item:
            if path not in ("/healthz", "/readyz"):
                yield method.upper(), path.replace("{video_id}", "0" * 32)


def test_every_endpoint_but_health_needs_a_valid_key(tenants):
    d, key_a, key_b = tenants
    with client(d.url) as anon, client(d.url, "4rc_not-a-key-of-this-server-at-all") as wrong:
        assert anon.get("/healthz").status_code == 200 and anon.get("/readyz").status_code == 200
        ops = list(operations())
        assert ("GET", "/videos") in ops and ("GET", "/limits") in ops and ("GET", "/metrics") in ops
        for method, path in ops:
            for http, message in ((anon, "missing API key"), (wrong, "invalid API key")):
                r = http.request(method, path, json={} if method == "POST" and path != "/videos" else None)
                body = assert_error(r, 401, "unauthorized")
                assert message in body["message"] and r.headers["www-authenticate"] == "Bearer", (method, path)
        for header in ("Basic " + key_a, key_a, "Bearer", "Bearer x" + key_a):
            assert_error(anon.get("/videos", headers={"Authorization": header}), 401, "unauthorized")
    with client(d.url, key_a) as a, client(d.url, key_b) as b:
        limits = a.get("/limits").json()
        assert limits["auth_required"] is True and a.get("/model").status_code == 200
        # deployment-wide figures are for the operators' tenants (FOURRC_METRICS_TENANTS) only
        assert "fourrc_store_videos" in a.get("/metrics").text
        assert_error(b.get("/metrics"), 403, "forbidden")
        assert b.get("/limits").status_code == 200


# Routes that answer without a key: the probes, the API documentation and the viewer's pages and
# scripts (they hold no data; the viewer's calls to the API carry the key).
OPEN_ROUTES = {
    "/healthz": "/healthz",
    "/readyz": "/readyz",
    "/": "/",
    "/docs": "/docs",
    "/docs/oauth2-redirect": "/docs/oauth2-redirect",
    "/redoc": "/redoc",
    "/openapi.json": "/openapi.json",
    "/viewer": "/viewer",
    "/viewer/{video_id}": "/viewer/" + "0" * 32,
    "/viewer/static": "/viewer/static/viewer.js",
}


def route_paths(routes):
    """Every path an app answers (FastAPI keeps an included router's routes inside it)."""
    for route in routes:
        if hasattr(route, "path"):
            yield route.path
        else:
            yield from route_paths(route.original_router.routes)


def test_only_the_probes_docs_and_viewer_pages_are_open(tenants):
    from fourrc.server.app import create_app

    d, _, _ = tenants
    routes = set(route_paths(create_app(start_services=False).routes))
    documented = set(spec()["paths"])  # each needs a key but the probes (the test above)
    assert routes - documented == set(OPEN_ROUTES) - {"/healthz", "/readyz"}, routes - documented
    with client(d.url) as anon:
        for path in OPEN_ROUTES.values():
            r = anon.get(path, follow_redirects=False)
            assert r.status_code in (200, 307), (path, r.status_code)
        page = anon.get("/viewer/" + "0" * 32).text
        assert "0" * 32 not in page  # the same page for every id: it holds nothing of the video


def test_tenants_never_see_each_others_videos(tenants, tmp_path):
    from support import write_synthetic_video

    d, key_a, key_b = tenants
    video = write_synthetic_video(tmp_path / "v.mp4", seed=5, frames=3)
    with client(d.url, key_a) as a, client(d.url, key_b) as b:
        ra, rb = upload(a, video), upload(b, video)
        assert ra.status_code == 202 and rb.status_code == 202, (ra.text, rb.text)  # no shared cache hit
        vid_a, vid_b = ra.json()["id"], rb.json()["id"]
        assert vid_a != vid_b  # the same bytes, salted per tenant
        wait_status(a, vid_a)
        wait_status(b, vid_b)
        assert [v["id"] for v in a.get("/videos").json()["videos"]] == [vid_a]
        assert [v["id"] for v in b.get("/videos").json()["videos"]] == [vid_b]
        # the same upload again is a cache hit for its own tenant only
        assert upload(a, video).json()["id"] == vid_a and upload(a, video).status_code == 200

        unknown = "f" * 32

        def probes(vid):
            yield "GET", f"/videos/{vid}", None
            yield "GET", f"/videos/{vid}/events", None
            yield "GET", f"/query?video_id={vid}&source=0", None
            yield "POST", "/query", {"video_id": vid, "pairs": [{"source": 0, "target": 1}]}
            yield "POST", f"/videos/{vid}/tracks", {"source": 0, "points": [[1, 1]]}
            yield "GET", f"/videos/{vid}/cameras", None
            yield "DELETE", f"/videos/{vid}", None

        for (method, path, body), (_, upath, ubody) in zip(probes(vid_a), probes(unknown)):
            theirs = b.request(method, path, json=body)
            never = b.request(method, upath, json=ubody)
            assert theirs.status_code == never.status_code == 404, (method, path, theirs.text)
            assert theirs.headers.keys() == never.headers.keys()
            # the same answer once the id asked for is swapped (but the request's own random id)
            same = {k: v for k, v in json.loads(theirs.text.replace(vid_a, unknown)).items() if k != "request_id"}
            assert same == {k: v for k, v in never.json().items() if k != "request_id"}, (theirs.text, never.text)
        # nothing of A's changed: still listed, still answering, same numbers as before B's tries
        q = msgpack_arrays(
            a.get(
                "/query",
                params={"video_id": vid_a, "source": 1, "target": 2, "fields": "motion"},
                headers={"Accept": "application/msgpack"},
            )
        )
        assert q["fields"]["motion"].shape == (84, 112, 3)
        assert a.get(f"/videos/{vid_a}").json()["status"] == "ready"
        # A deletes its video: gone for A, B's own copy untouched
        assert a.delete(f"/videos/{vid_a}").status_code == 204
        assert_error(a.get(f"/videos/{vid_a}"), 404, "not_found")
        assert a.get("/videos").json() == {"videos": [], "total": 0, "limit": 100, "offset": 0}
        assert b.get(f"/videos/{vid_b}").json()["status"] == "ready"
        assert b.get("/query", params={"video_id": vid_b, "source": 0, "fields": "depth"}).status_code == 200
