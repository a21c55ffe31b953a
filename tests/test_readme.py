"""The README's curl and SDK quickstarts, extracted from README.md itself and run against a live
server, so the README cannot drift from what the server does."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from live_server import LiveServer
from support import ROOT, TEST_DATA, readme_block

README = (ROOT / "README.md").read_text()
README_URL = "http://127.0.0.1:8000"


def snippet(name: str) -> str:
    match = re.search(rf"<!-- readme-test: {name} -->\s*```\w+\n(.*?)```", README, re.S)
    assert match, f"README has no snippet marked readme-test: {name}"
    return match.group(1)


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    if not (TEST_DATA / "bikes.mp4").exists():
        pytest.skip("tests/data/bikes.mp4 missing: run `make testdata`")
    with LiveServer(tmp_path_factory.mktemp("readme-server")) as live:
        yield live


def localise(code: str, server: LiveServer) -> str:
    return code.replace(README_URL, server.url).replace("tests/data/", f"{TEST_DATA}/")


def test_curl_quickstart(server, tmp_path):
    code = localise(snippet("curl"), server)
    proc = subprocess.run(
        ["bash", "-euo", "pipefail", "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=900
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("depth 98 x 168") or proc.stdout.startswith("depth ")
    frame3 = json.loads((tmp_path / "frame3.json").read_text())
    assert set(frame3["fields"]) == {"depth", "extrinsics", "intrinsics"}
    assert np.asarray(frame3["fields"]["extrinsics"]).shape == (3, 4)
    target = json.loads((tmp_path / "p3_at_10.json").read_text())
    assert target["source"] == 3 and target["target"] == 10 and set(target["fields"]) == {"points_target"}
    tracks = json.loads((tmp_path / "tracks.json").read_text())
    assert np.asarray(tracks["tracks"]).shape == (16, 2, 3)
    cameras = json.loads((tmp_path / "cameras.json").read_text())
    assert np.asarray(cameras["extrinsics"]).shape == (16, 3, 4)


def test_shell_quickstart(server, tmp_path):
    import os
    from pathlib import Path

    code = localise(snippet("shell"), server)
    env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
    env.update(FOURRC_URL=server.url, PATH=f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}")
    proc = subprocess.run(
        ["bash", "-euo", "pipefail", "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=900, env=env
    )
    assert proc.returncode == 0, proc.stderr
    assert "100% done" in proc.stderr
    assert json.loads((tmp_path / "status.json").read_text())["status"] == "ready"
    with np.load(tmp_path / "p3_at_10.npz") as z:
        assert int(z["source"]) == 3 and int(z["target"]) == 10 and {"points_target", "motion"} <= set(z.files)
    with np.load(tmp_path / "frame3.npz") as z:
        assert z["colors"].dtype == np.uint8 and z["colors"].shape == z["points"].shape


def test_sdk_quickstart(server, tmp_path):
    code = localise(snippet("sdk"), server)
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("16 frames of")
    for name in ("frame0.ply", "frame0_at_8.ply", "tracks.ply"):
        assert (tmp_path / name).read_bytes().startswith(b"ply\nformat binary_little_endian 1.0\n")


def test_configuration_table_is_current():
    from fourrc.server.cli_settings import settings_table

    assert readme_block("settings-table") == settings_table(), (
        "README's configuration table is stale: regenerate it from fourrc.server.cli_settings.settings_table()"
    )
