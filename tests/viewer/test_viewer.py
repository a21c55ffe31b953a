"""The browser viewer (``/viewer``), driven in headless Debian chromium through Playwright, against
a real deployment: an API replica and a ``fourrc worker`` on Redis, with an API key, and a real
upload of tests/data/bikes.mp4 made through the page's own form.

The page's API calls are checked twice: by the counts the page keeps (``window.fourrcViewer``)
and by the server's own /metrics (head calls by head, encoder runs).

Skipped without chromium (/usr/bin/chromium) or playwright, unless FOURRC_VIEWER_REQUIRED=1.
FOURRC_VIEWER_SCREENSHOT=PATH writes a screenshot of the viewer with tracks drawn (docs/viewer.png).
"""

from __future__ import annotations

import base64
import io
import os
import re
from pathlib import Path

import httpx
import numpy as np
import pytest
from live_server import Deployment
from support import TEST_DATA

from fourrc.client import Client
from fourrc.server.auth import key_line, new_key

pytestmark = pytest.mark.redis

CHROMIUM = "/usr/bin/chromium"
LAUNCH_ARGS = [
    "--headless",
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
BIKES = TEST_DATA / "bikes.mp4"
FRAMES = 8
RESOLUTION = 280  # processed 280 x 112 from the 640 x 272 video: fast, and enough to see
WAIT_MS = 60_000


def _missing() -> str | None:
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright is not installed (pip install playwright)"
    if not Path(CHROMIUM).exists():
        return f"no chromium at {CHROMIUM} (apt-get install chromium)"
    if not BIKES.exists():
        return "tests/data/bikes.mp4 missing: run `make testdata`"
    return None


@pytest.fixture(scope="module")
def deployment(tmp_path_factory, redis_url):
    missing = _missing()
    if missing:
        if os.environ.get("FOURRC_VIEWER_REQUIRED") == "1":
            pytest.fail(f"FOURRC_VIEWER_REQUIRED=1 but {missing}")
        pytest.skip(missing)
    tmp = tmp_path_factory.mktemp("viewer")
    key = new_key()
    keys_file = tmp / "api-keys"
    keys_file.write_text(key_line("viewer", key) + "\n")
    d = Deployment(tmp, redis_url, env={"FOURRC_API_KEYS_FILE": str(keys_file)})
    try:
        d.start()
        yield d, key
    finally:
        d.stop()


@pytest.fixture(scope="module")
def browser(deployment):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=LAUNCH_ARGS, headless=True)
        try:
            yield b
        finally:
            b.close()


class Console:
    """Console errors and uncaught exceptions of a page (each test asserts there were none)."""

    def __init__(self, page, allow: tuple[str, ...] = ()):
        self.errors: list[str] = []
        self.allow = allow
        page.on("console", self._console)
        page.on("pageerror", lambda exc: self.errors.append(f"pageerror: {exc}"))

    def _console(self, msg):
        if msg.type == "error" and not any(a in msg.text for a in self.allow):
            self.errors.append(f"console: {msg.text}")


@pytest.fixture(scope="module")
def viewer(deployment, browser):
    """The viewer of bikes.mp4, uploaded through /viewer's form; the worker starts only once the
    page shows the video queued, so that the progress from the event stream is certain."""
    d, key = deployment
    context = browser.new_context(viewport={"width": 1280, "height": 760})
    page = context.new_page()
    console = Console(page)
    page.goto(f"{d.url}/viewer#key={key}")
    page.wait_for_selector("body[data-state=ready]", timeout=WAIT_MS)
    assert "#key" not in page.url and "key=" not in page.url  # the key left the address bar
    assert "No videos yet" in page.inner_text("#list-message")
    page.set_input_files("#file", str(BIKES))
    page.fill("#max-frames", str(FRAMES))
    page.fill("#resolution", str(RESOLUTION))
    page.click("#upload-button")
    page.wait_for_url(re.compile(r".*/viewer/[0-9a-f]{32}$"), timeout=WAIT_MS)
    video_id = page.url.rsplit("/", 1)[1]
    page.wait_for_selector("body[data-state=encoding]", timeout=WAIT_MS)
    assert page.inner_text("#video-status") == "queued"
    worker = d.worker("w1")
    worker.wait_started()
    page.wait_for_selector("body[data-state=ready]", timeout=WAIT_MS * 2)
    wait_idle(page)
    yield page, video_id, console, d, key
    context.close()


def wait_idle(page):
    """Every API call of the page answered, and a frame drawn since."""
    page.wait_for_function("() => document.body.dataset.pending === '0'", timeout=WAIT_MS)
    page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def canvas_pixels(page) -> np.ndarray:
    """The WebGL canvas's own buffer (toDataURL; the renderer preserves its drawing buffer)."""
    from PIL import Image

    url = page.evaluate("document.getElementById('scene').toDataURL('image/png')")
    png = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


def changed_share(a: np.ndarray, b: np.ndarray) -> float:
    return float((np.abs(a - b).max(axis=2) > 8).mean())


def metrics(d: Deployment, key: str) -> dict[str, float]:
    text = httpx.get(d.url + "/metrics", headers={"Authorization": f"Bearer {key}"}, timeout=30).text
    out = {}
    for name, pattern in (
        ("motion", r'^fourrc_head_calls_total\{head="motion"\} (\S+)$'),
        ("geometry", r'^fourrc_head_calls_total\{head="geometry"\} (\S+)$'),
        ("encoder_runs", r"^fourrc_encoder_runs_total (\S+)$"),
    ):
        m = re.search(pattern, text, re.M)
        out[name] = float(m.group(1)) if m else 0.0
    return out


def stats(page) -> dict:
    return page.evaluate("({...window.fourrcViewer.stats})")


def test_upload_form_and_progress_from_the_event_stream(viewer):
    page, video_id, console, d, key = viewer
    seen = page.evaluate("window.fourrcViewer.statuses")
    assert seen[0] == "queued" and seen[-1] == "ready" and "encoding" in seen, seen
    upload = page.evaluate("JSON.parse(sessionStorage.getItem('fourrc.lastUpload'))")
    size = BIKES.stat().st_size
    assert upload["id"] == video_id and int(upload["sent"]) == int(upload["total"]) == size  # the bar got to the end
    assert page.inner_text("#upload-note") == f"uploaded {size / 1e6:.2f} MB"
    assert page.is_hidden("#progress-section") and page.inner_text("#video-status") == "ready"
    status = httpx.get(f"{d.url}/videos/{video_id}", headers={"Authorization": f"Bearer {key}"}).json()
    assert status["frame_count"] == FRAMES and status["status"] == "ready"
    # one geometry query for frame 0, its image, the cameras; nothing else yet
    assert stats(page) == {"geometry": 1, "motion": 0, "tracks": 0, "frames": 1}
    assert console.errors == []


def test_the_point_cloud_is_drawn(viewer):
    page, _, console, _, _ = viewer
    pixels = canvas_pixels(page)
    assert pixels.shape[:2] == tuple(
        page.evaluate("[document.getElementById('scene').height, document.getElementById('scene').width]")
    )
    assert pixels.var() > 100, pixels.var()  # not a blank (single-colour) canvas
    drawn = page.evaluate("window.fourrcViewer.drawn")
    assert drawn["points"] > 0.8 * drawn["total"] and drawn["total"] > 10_000, drawn
    assert console.errors == []


def test_time_slider_runs_one_motion_query_per_new_time_and_never_the_encoder(viewer):
    page, _, console, d, key = viewer
    before, shown = metrics(d, key), canvas_pixels(page)
    counts = stats(page)
    page.fill("#time", str(FRAMES - 1))
    wait_idle(page)
    after = metrics(d, key)
    assert stats(page) == {**counts, "motion": counts["motion"] + 1}
    assert after["motion"] == before["motion"] + 1  # one motion head call ...
    assert after["geometry"] == before["geometry"]  # ... the source's geometry is the page's
    assert after["encoder_runs"] == before["encoder_runs"]
    moved = canvas_pixels(page)
    assert changed_share(shown, moved) > 0.002, changed_share(shown, moved)
    assert page.inner_text("#time-label").endswith(f"(frame {FRAMES - 1})")
    # back to a time already seen, and forth again: drawn from the page's cache, no query
    page.fill("#time", "0")
    wait_idle(page)
    assert changed_share(shown, canvas_pixels(page)) == 0.0
    page.fill("#time", str(FRAMES - 1))
    wait_idle(page)
    assert changed_share(moved, canvas_pixels(page)) == 0.0
    assert stats(page)["motion"] == counts["motion"] + 1 and metrics(d, key) == after
    assert console.errors == []


def test_play_asks_each_time_once(viewer):
    page, _, console, d, key = viewer
    before, counts = metrics(d, key), stats(page)
    page.click("#play-button")
    # frames 0 (the source) and the last are known already: the loop asks the other ones, once
    page.wait_for_function(
        f"() => window.fourrcViewer.stats.motion === {counts['motion'] + FRAMES - 2}", timeout=WAIT_MS
    )
    page.wait_for_function("() => window.fourrcViewer.target === 0", timeout=WAIT_MS)  # a second loop
    page.click("#play-button")
    page.wait_for_timeout(400)  # the step under way ends
    page.fill("#time", str(FRAMES - 1))
    wait_idle(page)
    after = metrics(d, key)
    assert stats(page)["motion"] == counts["motion"] + FRAMES - 2
    assert after["motion"] == before["motion"] + FRAMES - 2 and after["encoder_runs"] == before["encoder_runs"]
    assert page.inner_text("#play-button") == "▶ Play τ"
    assert console.errors == []


def test_a_click_on_the_frame_tracks_that_pixel_through_every_frame(viewer):
    page, video_id, console, d, key = viewer
    H, W = page.evaluate("window.fourrcViewer.video.image_size")
    before = canvas_pixels(page)
    box = page.locator("#frame-image").bounding_box()
    page.mouse.click(box["x"] + 0.3 * box["width"], box["y"] + 0.6 * box["height"])
    page.wait_for_function("() => window.fourrcViewer.tracks.length === 1", timeout=WAIT_MS)
    wait_idle(page)
    (track,) = page.evaluate("window.fourrcViewer.tracks")
    assert track["targets"] == list(range(FRAMES)) and track["source"] == 0
    positions = np.array(track["positions"], dtype=np.float64)
    assert positions.shape == (FRAMES, 3) and np.isfinite(positions).all()
    assert abs(track["pixel"][0] - (0.3 * W - 0.5)) < 2 and abs(track["pixel"][1] - (0.6 * H - 0.5)) < 2
    # the polyline drawn is the track: its vertices are the API's positions
    line = np.array(page.evaluate("window.fourrcViewer.trackVertices(0)"), dtype=np.float64)
    np.testing.assert_allclose(line.reshape(-1, 3), positions, rtol=1e-5, atol=1e-6)
    assert changed_share(before, canvas_pixels(page)) > 0
    # the page's msgpack decoding gives the SDK's numbers
    with Client(d.url, api_key=key) as sdk_client:
        sdk = sdk_client.get_video(video_id).tracks(0, [track["pixel"]])
    np.testing.assert_allclose(positions, np.asarray(sdk.tracks)[:, 0], rtol=1e-6, atol=1e-6)
    # a grid of 48 in one call
    counts = stats(page)
    page.click("#grid-button")
    page.wait_for_function("() => window.fourrcViewer.tracks.length === 49", timeout=WAIT_MS)
    wait_idle(page)
    assert stats(page)["tracks"] == counts["tracks"] + 1
    grid = page.evaluate("window.fourrcViewer.tracks.slice(1).map(t => t.positions)")
    assert np.isfinite(np.array(grid, dtype=np.float64)).all()
    # a click on a drawn point in 3D (the most confident one) tracks its pixel
    x, y = page.evaluate("window.fourrcViewer.screenOf(0)")
    page.mouse.click(x, y)
    page.wait_for_function("() => window.fourrcViewer.tracks.length === 50", timeout=WAIT_MS)
    wait_idle(page)
    shot = os.environ.get("FOURRC_VIEWER_SCREENSHOT")
    if shot:
        page.screenshot(path=shot)
    assert console.errors == []


def test_camera_geometry_matches_numpy(viewer):
    """geometry.js's camera centres and frustum corners, against numpy on the API's cameras."""
    page, video_id, _, d, key = viewer
    with Client(d.url, api_key=key) as sdk_client:
        cams = sdk_client.get_video(video_id).cameras()
    E, K = np.asarray(cams.extrinsics, np.float64), np.asarray(cams.intrinsics, np.float64)
    H, W = page.evaluate("window.fourrcViewer.video.image_size")
    got = page.evaluate(
        """([E, K, H, W]) => import('/viewer/static/geometry.js').then(G => E.map((e, j) => ({
            centre: G.cameraCenter(e.flat()), frustum: G.frustumSegments(e.flat(), K[j].flat(), H, W, 2)})))""",
        [E.tolist(), K.tolist(), H, W],
    )
    for j, g in enumerate(got):
        R, t = E[j, :, :3], E[j, :, 3]
        centre = -R.T @ t
        np.testing.assert_allclose(g["centre"], centre, atol=1e-9)
        corner = R.T @ (2 * np.linalg.inv(K[j]) @ np.array([W - 0.5, H - 0.5, 1.0]) - t)  # bottom-right, depth 2
        np.testing.assert_allclose(np.array(g["frustum"]).reshape(-1, 3)[5], corner, atol=1e-9)


def test_a_new_source_frame_is_one_geometry_query(viewer):
    page, _, console, d, key = viewer
    page.click("#clear-button")
    wait_idle(page)
    before, shown, counts = metrics(d, key), canvas_pixels(page), stats(page)
    page.fill("#source", "3")
    wait_idle(page)
    after = metrics(d, key)
    # the geometry of frame 3 and, the time slider being at the last frame, its motion there
    assert stats(page) == {
        **counts,
        "geometry": counts["geometry"] + 1,
        "motion": counts["motion"] + 1,
        "frames": counts["frames"] + 1,
    }
    assert after["geometry"] == before["geometry"] + 1 and after["motion"] == before["motion"] + 1
    assert after["encoder_runs"] == before["encoder_runs"]
    assert changed_share(shown, canvas_pixels(page)) > 0.002
    assert console.errors == []


def test_without_the_key_the_page_asks_for_it(viewer, browser):
    _, video_id, _, d, key = viewer
    context = browser.new_context()
    page = context.new_page()
    # the 401s that make the page ask are the browser's "failed to load" console errors
    console = Console(page, allow=("status of 401",))
    try:
        page.goto(f"{d.url}/viewer/{video_id}")
        page.wait_for_selector("#key-dialog[open]", timeout=WAIT_MS)
        assert "needs an API key" in page.inner_text("#key-dialog .key-message")
        page.fill("#key-input", "4rc_not-a-key-of-this-server")
        page.click("#key-dialog button[type=submit]")
        page.wait_for_function(
            "() => document.querySelector('#key-dialog[open]') && "
            "document.querySelector('#key-dialog .key-message').textContent.includes('refused')",
            timeout=WAIT_MS,
        )
        page.fill("#key-input", key)
        page.click("#key-dialog button[type=submit]")
        page.wait_for_selector("body[data-state=ready]", timeout=WAIT_MS)
        wait_idle(page)
        assert canvas_pixels(page).var() > 100
        assert page.evaluate("sessionStorage.getItem('fourrc.apiKey')") == key
        # the page itself holds no data: it is open, and every API route behind it is not
        assert httpx.get(f"{d.url}/viewer/{video_id}").status_code == 200
        assert httpx.get(f"{d.url}/videos/{video_id}").status_code == 401
        assert console.errors == []
    finally:
        context.close()


def test_the_list_and_the_errors_a_person_sees(viewer, browser):
    _, video_id, _, d, key = viewer
    context = browser.new_context()
    page = context.new_page()
    # the browser reports each error answer as a "failed to load" console error
    console = Console(page, allow=("status of 404", "status of 422"))
    try:
        page.goto(f"{d.url}/viewer/{'f' * 32}#key={key}")
        page.wait_for_selector("body[data-state=error]", timeout=WAIT_MS)
        assert f"no video with id {'f' * 32}" in page.inner_text("#message")
        page.goto(f"{d.url}/viewer")  # the key stays with the tab
        page.wait_for_selector("body[data-state=ready]", timeout=WAIT_MS)
        assert page.locator(f"a[href='/viewer/{video_id}']").count() == 1
        assert page.inner_text("#video-count") == "(1)" and "ready" in page.inner_text("#videos tbody")
        noise = {"name": "noise.mp4", "mimeType": "video/mp4", "buffer": np.random.default_rng(0).bytes(50_000)}
        page.set_input_files("#file", files=[noise])
        page.click("#upload-button")
        page.wait_for_function(
            "() => document.getElementById('upload-text').textContent.startsWith('upload failed')", timeout=WAIT_MS
        )
        assert "undecodable_video, HTTP 422" in page.inner_text("#upload-text")
        assert page.url == f"{d.url}/viewer" and page.is_enabled("#upload-button")
        assert console.errors == []
    finally:
        context.close()


def test_pages_and_scripts_are_served_with_their_headers(deployment):
    d, _ = deployment
    with httpx.Client(base_url=d.url) as http:
        for path in ("/viewer", "/viewer/" + "0" * 32):
            r = http.get(path)
            assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
            assert "script-src" not in r.headers["content-security-policy"]  # default-src 'self' covers it
            assert "default-src 'self'" in r.headers["content-security-policy"]
        for name in ("api.js", "geometry.js", "viewer.js", "list.js", "viewer.css", "vendor/vendor.js"):
            r = http.get(f"/viewer/static/{name}")
            assert r.status_code == 200, name
        assert http.get("/viewer/static/nothing.js").status_code == 404
        for escape in ("/viewer/static/..%2F..%2Fapp.py", "/viewer/static/%2e%2e/%2e%2e/app.py"):
            assert http.get(escape).status_code == 404, escape  # nothing outside static/
