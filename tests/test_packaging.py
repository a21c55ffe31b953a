"""The one-namespace layout: every package folder is listed in pyproject.toml, and the client
imports without the server stack."""

from __future__ import annotations

import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _config():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_package_folder_is_listed():
    cfg = _config()
    # folders of data only (no __init__.py, e.g. the viewer's static files) are listed with their
    # package-data, so that setuptools ships them as the packages it sees them as
    data_only = {p for p in cfg["package-data"] if not (_folder(cfg, p) / "__init__.py").exists()}
    assert all(_folder(cfg, p).is_dir() for p in data_only), data_only
    listed = set(cfg["packages"]) - data_only
    found = set()
    for pkg, folder in cfg["package-dir"].items():
        base = ROOT / folder
        for init in base.rglob("__init__.py"):
            rel = init.parent.relative_to(base)
            found.add(".".join([pkg, *rel.parts]) if rel.parts else pkg)
    assert found == listed, f"unlisted: {sorted(found - listed)}, stale: {sorted(listed - found)}"


def _folder(cfg, package: str) -> Path:
    """The folder of a dotted package name, through package-dir."""
    parts = package.split(".")
    for n in range(len(parts), 0, -1):
        base = cfg["package-dir"].get(".".join(parts[:n]))
        if base is not None:
            return ROOT / base / Path(*parts[n:])
    raise AssertionError(f"{package} is under no package-dir entry")


def test_the_wheel_ships_the_viewer(tmp_path):
    """The browser viewer's pages, scripts, bundled libraries and their licences are in the wheel."""
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            str(ROOT),
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    (wheel,) = tmp_path.glob("fourrc-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    static = ROOT / "server" / "viewer" / "static"
    expected = {
        f"fourrc/server/viewer/static/{p.relative_to(static).as_posix()}" for p in static.rglob("*") if p.is_file()
    }
    assert expected <= names, sorted(expected - names)
    for name in ("vendor/vendor.js", "vendor/LICENSE.three.txt", "vendor/LICENSE.msgpack.txt", "vendor/VERSIONS.txt"):
        assert f"fourrc/server/viewer/static/{name}" in names
    assert "fourrc/server/api/routers/viewer.py" in names


def test_client_imports_without_torch_or_server_stack():
    code = (
        "import sys, fourrc, fourrc.client, fourrc.cli;"
        "bad = [m for m in ('torch', 'onnxruntime', 'fastapi', 'redis', 'cv2') if m in sys.modules];"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
