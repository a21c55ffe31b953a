"""The README's curl, shell and SDK quickstarts, extracted from README.md itself and run against a
live server, so the README cannot drift from what the server does; and the documentation's shape:
the README stays short, every relative link in it and in docs/ resolves."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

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


def run_shell(code: str, cwd: Path, server: LiveServer) -> subprocess.CompletedProcess:
    """``code`` under ``bash -euo pipefail`` (a script's settings), with this venv's ``fourrc`` first
    on the path and no FOURRC_* variable of the caller but the server's URL."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
    env.update(FOURRC_URL=server.url, PATH=f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}")
    return subprocess.run(
        ["bash", "-euo", "pipefail", "-c", code], cwd=cwd, capture_output=True, text=True, timeout=900, env=env
    )


def test_curl_quickstart(server, tmp_path):
    proc = run_shell(localise(snippet("curl"), server), tmp_path, server)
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
    proc = run_shell(localise(snippet("shell"), server), tmp_path, server)
    assert proc.returncode == 0, proc.stderr
    assert "100% done" in proc.stderr
    assert json.loads((tmp_path / "status.json").read_text())["status"] == "ready"
    with np.load(tmp_path / "p3_at_10.npz") as z:
        assert int(z["source"]) == 3 and int(z["target"]) == 10 and {"points_target", "motion"} <= set(z.files)
    with np.load(tmp_path / "frame3.npz") as z:
        assert z["colors"].dtype == np.uint8 and z["colors"].shape == z["points"].shape
    import trimesh

    scene = trimesh.load(tmp_path / "scene.glb")
    clouds = [g for g in scene.geometry.values() if isinstance(g, trimesh.PointCloud)]
    assert clouds and len(clouds[0].vertices) > 0


def test_sdk_quickstart(server, tmp_path):
    code = localise(snippet("sdk"), server)
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("16 frames of")
    for name in ("frame0.ply", "frame0_at_8.ply", "tracks.ply"):
        assert (tmp_path / name).read_bytes().startswith(b"ply\nformat binary_little_endian 1.0\n")


def failing(code: str, sampling: str) -> str:
    """``code`` with its upload's ``sampling`` asking to start past the clip's end: the server accepts
    the upload (202) and its encode fails (``empty_sampling``)."""
    assert sampling in code
    return code.replace(sampling, sampling + ("&start=999" if "=" in sampling else " --start 999"))


def test_curl_quickstart_stops_when_the_encode_fails(server, tmp_path):
    proc = run_shell(failing(localise(snippet("curl"), server), "max_frames=16"), tmp_path, server)
    assert proc.returncode != 0, proc.stdout
    assert '"status":"failed"' in proc.stderr  # the last event, shown
    assert not (tmp_path / "frame3.json").exists()


def test_shell_quickstart_stops_when_the_encode_fails(server, tmp_path):
    proc = run_shell(failing(localise(snippet("shell"), server), "--max-frames 16"), tmp_path, server)
    assert proc.returncode == 1, proc.stdout
    assert "fourrc upload:" in proc.stderr
    assert not (tmp_path / "status.json").exists()


@pytest.mark.slow
def test_sdk_quickstart_from_the_repository_root_with_a_client_only_install(server, tmp_path):
    """``pip install "./[client]"`` (not editable) into a fresh venv, then the SDK quickstart run from
    the repository root: no folder of the checkout may shadow the installed ``fourrc``, and the
    client needs neither torch nor the server stack."""
    source = tmp_path / "checkout"  # a copy, so that the build leaves nothing in the checkout
    shutil.copytree(
        ROOT,
        source,
        ignore=shutil.ignore_patterns(
            ".git", ".venv", ".cache", "tests", "weights", "runs", "build", "*.egg-info", "__pycache__", "node_modules"
        ),
    )
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("FOURRC_", "PYTHON", "VIRTUAL_ENV"))}

    def python(*args: str, cwd: Path = tmp_path) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(venv / "bin" / "python"), *args], cwd=cwd, capture_output=True, text=True, timeout=900, env=env
        )

    pip = python("-m", "pip", "install", "--quiet", f"{source}[client]")
    assert pip.returncode == 0, pip.stdout + pip.stderr
    server_stack = "('torch', 'fastapi', 'onnxruntime', 'redis', 'cv2')"
    absent = python("-c", f"import importlib.util as u; print([m for m in {server_stack} if u.find_spec(m)])")
    assert absent.stdout.strip() == "[]", absent.stdout + absent.stderr
    site = python("-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])").stdout.strip()

    # The imports happen with the repository root as the working directory (sys.path[0] for -c);
    # the quickstart's files are then written elsewhere.
    prelude = (
        "import os, fourrc, fourrc.client\n"
        f"assert fourrc.client.__file__.startswith({site!r}), fourrc.client.__file__\n"
        f"os.chdir({str(tmp_path)!r})\n"
    )
    proc = python("-c", prelude + localise(snippet("sdk"), server), cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("16 frames of")
    for name in ("frame0.ply", "frame0_at_8.ply", "tracks.ply"):
        assert (tmp_path / name).read_bytes().startswith(b"ply\nformat binary_little_endian 1.0\n")


def test_configuration_table_is_current():
    from fourrc.server.cli_settings import settings_table

    assert readme_block("settings-table", "docs/configuration.md") == settings_table(), (
        "docs/configuration.md's settings table is stale: regenerate it from "
        "fourrc.server.cli_settings.settings_table()"
    )


def test_readme_is_short():
    assert len(README.splitlines()) < 200, "the README is the newcomer's page: move details into docs/"


def test_readme_says_nothing_about_the_projects_own_machines_or_ci():
    found = re.findall(r".{0,40}(?:\bCI\b|\.ci/|our machines|this machine|project's machines).{0,40}", README)
    assert not found, found


def markdown_pages() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "weights").glob("*/README.md"))]


def heading_anchors(page: Path) -> set[str]:
    """GitHub's anchors of the page's headings: lower case, punctuation dropped, spaces to '-'."""
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    anchors = set()
    for heading in re.findall(r"^#{1,6} +(.+?) *$", text, re.M):
        anchors.add(re.sub(r"[^\w\- ]", "", heading.lower()).replace(" ", "-"))
    return anchors


def relative_links(page: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    targets = re.findall(r"\]\(([^)\s]+)(?: \"[^\"]*\")?\)", text)
    return [t for t in targets if not re.match(r"[a-z]+:", t)]


def test_every_relative_link_in_the_docs_resolves():
    broken = []
    for page in markdown_pages():
        for target in relative_links(page):
            path, _, anchor = target.partition("#")
            resolved = (page.parent / path).resolve() if path else page
            rel = resolved.relative_to(ROOT).as_posix() if resolved.is_relative_to(ROOT) else str(resolved)
            if not resolved.exists():
                broken.append(f"{page.relative_to(ROOT)}: {rel}")
            elif anchor and resolved.suffix == ".md" and anchor not in heading_anchors(resolved):
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken, broken
    assert markdown_pages()[0] == ROOT / "README.md" and len(markdown_pages()) >= 6
