"""The shell workflow against a live server: ``fourrc upload --wait``, ``status``, ``query``,
``export``, ``view``, as subprocesses (what a user types), the server from ``$FOURRC_URL``."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from helpers import FRAMES, RESOLUTION
from live_server import LiveServer
from support import ROOT, TEST_DATA


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """A server with the default upload limit (the SDK tests' server takes only tiny files)."""
    with LiveServer(tmp_path_factory.mktemp("shell-server")) as s:
        yield s


def fourrc(*args: str, url: str, timeout: float = 300, env: dict | None = None) -> subprocess.CompletedProcess:
    env = {**{k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}, **(env or {})}
    env["FOURRC_URL"] = url
    return subprocess.run(
        [sys.executable, "-m", "fourrc", *args], cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout
    )


def test_upload_wait_prints_progress_and_the_id_then_status_and_query(server, tmp_path):
    bikes = TEST_DATA / "bikes.mp4"
    done = fourrc("upload", str(bikes), "--wait", "--max-frames", "4", "--resolution", "112", url=server.url)
    assert done.returncode == 0, done.stderr
    vid = done.stdout.strip()
    assert len(vid.split()) == 1 and vid  # the id alone on stdout
    assert "uploading" in done.stderr and "100% done" in done.stderr and f"{vid}: ready, 4 frames" in done.stderr
    assert "[##############################]" in done.stderr  # the bar, full at the end

    status = fourrc("status", vid, url=server.url)
    assert status.returncode == 0 and json.loads(status.stdout)["status"] == "ready"

    out = tmp_path / "q.npz"
    q = fourrc(
        "query",
        vid,
        "--source",
        "1",
        "--target",
        "3",
        "--fields",
        "points_target,colors",
        "--out",
        str(out),
        url=server.url,
    )
    assert q.returncode == 0, q.stderr
    with np.load(out) as z:
        assert set(z.files) == {"points_target", "colors", "source", "target", "target_time"}
        assert z["points_target"].shape[-1] == 3 and z["colors"].dtype == np.uint8 and int(z["target"]) == 3


def test_upload_of_an_undecodable_file_exits_non_zero_with_the_servers_message(fourrc_server, tmp_path):
    bad = tmp_path / "noise.mp4"
    bad.write_bytes(os.urandom(4096))
    done = fourrc("upload", str(bad), "--wait", url=fourrc_server.url)
    assert done.returncode == 1
    assert "fourrc upload:" in done.stderr and "undecodable_video" in done.stderr
    missing = fourrc("status", "no-such-video", url=fourrc_server.url)
    assert missing.returncode == 1 and "not_found" in missing.stderr
    nofile = fourrc("upload", str(tmp_path / "absent.mp4"), url=fourrc_server.url)
    assert nofile.returncode == 2 and "no such file" in nofile.stderr


def test_a_failed_encode_exits_non_zero(fourrc_server, sample_video):
    # 422 on upload is the refusal above; a video accepted but asking for more frames than it has
    # is refused at encode time: --wait reports the failure
    done = fourrc(
        "upload",
        str(sample_video),
        "--wait",
        "--start",
        "999",
        "--resolution",
        str(RESOLUTION),
        "--max-frames",
        str(FRAMES),
        url=fourrc_server.url,
    )
    assert done.returncode == 1 and "fourrc upload:" in done.stderr, (done.stdout, done.stderr)


def test_export_writes_the_format_and_a_missing_extra_is_one_line_exit_2(video, fourrc_server, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    out = tmp_path / "scene.ply"
    done = fourrc("export", video.id, "--format", "ply", "--target", "1", "--out", str(out), url=fourrc_server.url)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == str(out)
    H, W = video.image_size
    assert len(trimesh.load(out).vertices) == video.frame_count * H * W

    blocker = tmp_path / "no-rerun" / "rerun"  # rerun-sdk made unimportable for the command
    blocker.mkdir(parents=True)
    (blocker / "__init__.py").write_text('raise ImportError("rerun-sdk is not installed here")\n')
    rrd = tmp_path / "scene.rrd"
    done = fourrc(
        "export",
        video.id,
        "--format",
        "rrd",
        "--out",
        str(rrd),
        url=fourrc_server.url,
        env={"PYTHONPATH": str(blocker.parent)},
    )
    assert done.returncode == 2 and not rrd.exists()
    (line,) = done.stderr.strip().splitlines()
    assert line.startswith("fourrc export: error: RRD export needs rerun-sdk") and "fourrc[rerun]" in line

    missing = fourrc("export", "no-such-video", "--format", "ply", "--out", str(out), url=fourrc_server.url)
    assert missing.returncode == 1 and "not_found" in missing.stderr


def test_view_prints_the_url_without_the_key_and_opens_it_with_the_key_in_the_fragment(video, fourrc_server, tmp_path):
    opened = tmp_path / "opened.txt"
    browser = tmp_path / "browser.sh"
    browser.write_text(f'#!/bin/sh\necho "$1" > {opened}\n')
    browser.chmod(0o755)
    env = {"BROWSER": str(browser), "FOURRC_API_KEY": "k-secret-1"}
    done = fourrc("view", video.id, url=fourrc_server.url, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"{fourrc_server.url}/viewer/{video.id}" and "k-secret-1" not in done.stdout
    assert opened.read_text().strip() == f"{fourrc_server.url}/viewer/{video.id}#key=k-secret-1"

    opened.unlink()
    unknown = fourrc("view", "no-such-video", url=fourrc_server.url, env=env)
    assert unknown.returncode == 1 and "not_found" in unknown.stderr and not opened.exists()
