"""``manifest.json``: what an export folder holds, and the checks that decide whether it can be used.

No torch and no onnxruntime here: the API process reads manifests with the standard library only.

Layout of an export folder (``fourrc heads --out DIR`` or ``ensure_export``'s cache entry)::

    DIR/manifest.json
    DIR/geometry.onnx     patch_tokens, camera_token -> depth ... points
    DIR/geometry_scaled.onnx  patch_tokens, camera_token, output_grid (B,Ho,Wo) -> the same at (Ho, Wo)
    DIR/camera.onnx       camera_token, image_size   -> extrinsics, intrinsics
    DIR/motion.onnx       source_tokens, target_tokens, target_time_token (B,4,2C) -> motion, motion_conf
                          (absent for a checkpoint without a motion head: "motion": null)

Each model is ONE self-contained ``.onnx`` file (weights inside) while it is under the 2 GB
protobuf limit; a larger one is saved with its weights in ``<name>.onnx.data`` beside it, and the
manifest lists that file too (``files``), so the checks below require the pair.

The manifest holds no timestamp and no machine path: two exports of the same checkpoint with the
same options and library versions give byte-identical manifests (and model files).
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

# 2: geometry_scaled.onnx joined the heads; 3: the DPTs' UV embedding by axis (the same outputs,
# faster graphs); 4: the int8 motion head's DPT convs are int8 too, and the geometry heads unproject
# points in one homogeneous product; 5: the DPTs' x2 resizes have constant scales (ORT's blocked
# upsample).  A cached export of another version is stale and is made again
# (``ensure_export``), so a server never starts without a head it expects, nor on slower graphs.
FORMAT_VERSION = 5
MANIFEST_NAME = "manifest.json"
HEAD_NAMES = ("geometry", "geometry_scaled", "camera", "motion")
# Smallest patch grid side the exported heads accept (DualDPT's stride-2 level needs >= 3; see
# fourrc.export.exporter).  The server refuses uploads whose frames would be smaller.
MIN_GRID = 3
MIN_FRAME_SIDE = MIN_GRID * 14  # px (14 px patches)
# Divisors k of geometry_scaled.onnx's output, (Ho, Wo) = (14h // k, 14w // k): the scales 1/2 and
# 1/4 (scale 1 is geometry.onnx).  The graph takes any Ho < 8h, Wo < 8w; these are what is served.
SCALED_DIVISORS = (2, 4)
MIN_OUTPUT_SIDE = 2  # align-corners resampling puts pixel j at j·(W−1)/(Wo−1): Wo >= 2


class ExportError(RuntimeError):
    """An export folder that cannot be used."""


class IncompleteExportError(ExportError):
    """The folder has no readable manifest, or a file the manifest lists is missing or truncated."""


class StaleExportError(ExportError):
    """The export was made from another checkpoint (or by an incompatible fourrc)."""


class ExportParityError(ExportError):
    """The export-time check found ONNX Runtime outputs outside the tolerance of PyTorch eager."""


def reexport_hint(export_dir: str | os.PathLike) -> str:
    return (
        f"re-export with `fourrc heads --checkpoint <the checkpoint the server loads> --out {export_dir}` "
        "(or delete the folder and let the server's export cache rebuild it)"
    )


def manifest_bytes(manifest: dict[str, Any]) -> bytes:
    """Canonical serialisation: sorted keys, 2-space indent, trailing newline."""
    return (json.dumps(manifest, sort_keys=True, indent=2, ensure_ascii=True) + "\n").encode()


def write_manifest(export_dir: str | os.PathLike, manifest: dict[str, Any]) -> Path:
    path = Path(export_dir) / MANIFEST_NAME
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(manifest_bytes(manifest))
    os.replace(tmp, path)
    return path


def read_manifest(export_dir: str | os.PathLike) -> dict[str, Any]:
    path = Path(export_dir) / MANIFEST_NAME
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError as exc:
        raise IncompleteExportError(
            f"{export_dir}: no {MANIFEST_NAME}; not an export folder ({reexport_hint(export_dir)})"
        ) from exc
    except (OSError, ValueError) as exc:
        raise IncompleteExportError(f"{path}: unreadable manifest ({exc}); {reexport_hint(export_dir)}") from exc
    if not isinstance(data, dict):
        raise IncompleteExportError(f"{path}: manifest is not a JSON object; {reexport_hint(export_dir)}")
    return data


def file_digest(path: str | os.PathLike) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 22), b""):
            h.update(chunk)
    return h.hexdigest()


# Files this process has hashed, by identity (device, inode, size, mtime, ctime): a start-up that
# checks an export twice (ensure_export, then load_heads) reads every byte once.  The ctime
# changes on every write and cannot be set back (cp -p and rsync -t preserve the mtime only).
_verified: dict[tuple[int, int, int, int, int], str] = {}


def _digest_once(path: Path) -> str:
    st = path.stat()
    ident = (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)
    if ident not in _verified:
        _verified[ident] = file_digest(path)
    return _verified[ident]


def check_export(
    export_dir: str | os.PathLike,
    checkpoint_hash: str | None = None,
    fp16: bool | None = None,
    verify_digests: bool = True,
    made_by: dict[str, Any] | None = None,
    int8: bool | None = None,
) -> dict[str, Any]:
    """Read and check an export folder; returns its manifest.

    Raises :class:`StaleExportError` when the manifest's format version is not this code's, when
    ``checkpoint_hash`` is given and differs from the manifest's, when ``fp16`` is given and
    differs, when ``int8`` is given and differs (an int8 export says ``options.int8``), or when ``made_by`` (``{"fourrc": version, "opset": n}``) is given and the export was
    made by another fourrc version or at another opset (the server's cache: a new release may
    change the graphs); :class:`IncompleteExportError` when the manifest is malformed, or a listed
    file is missing or has the wrong size or sha256.  The sha256 check reads every byte once per
    process (two exports of one preset from different checkpoints have the same file sizes);
    ``verify_digests=False`` skips it.
    """
    export_dir = Path(export_dir)
    m = read_manifest(export_dir)
    try:
        return _check(export_dir, m, checkpoint_hash, fp16, verify_digests, made_by, int8)
    except (AttributeError, KeyError, TypeError, ValueError) as exc:
        raise IncompleteExportError(
            f"{export_dir}: malformed manifest ({type(exc).__name__}: {exc}); " + reexport_hint(export_dir)
        ) from exc


def _check(export_dir: Path, m: dict[str, Any], checkpoint_hash, fp16, verify_digests, made_by, int8) -> dict[str, Any]:
    if not isinstance(m, dict):
        raise TypeError("the manifest is not a JSON object")
    version = m.get("format_version")
    if version != FORMAT_VERSION:
        raise StaleExportError(
            f"{export_dir}: export format version {version!r}, this fourrc reads version {FORMAT_VERSION}; "
            + reexport_hint(export_dir)
        )
    found = (m.get("checkpoint") or {}).get("hash")
    if checkpoint_hash is not None and found != checkpoint_hash:
        raise StaleExportError(
            f"{export_dir}: stale or foreign export: it was made from checkpoint {found!r} "
            f"(preset {(m.get('checkpoint') or {}).get('preset')!r}) but the loaded checkpoint is "
            f"{checkpoint_hash!r}; " + reexport_hint(export_dir)
        )
    if fp16 is not None and bool((m.get("options") or {}).get("fp16")) != bool(fp16):
        raise StaleExportError(f"{export_dir}: export has fp16={not fp16}, fp16={fp16} was asked for")
    if int8 is not None and bool((m.get("options") or {}).get("int8")) != bool(int8):
        raise StaleExportError(f"{export_dir}: export has int8={not int8}, int8={int8} was asked for")
    if made_by is not None:
        found = {"fourrc": (m.get("versions") or {}).get("fourrc"), "opset": m.get("opset")}
        if found != made_by:
            raise StaleExportError(
                f"{export_dir}: made by fourrc {found['fourrc']} at opset {found['opset']}, "
                f"this is fourrc {made_by['fourrc']} at opset {made_by['opset']}; " + reexport_hint(export_dir)
            )
    models = m.get("models")
    if not isinstance(models, dict) or any(name not in models for name in HEAD_NAMES):
        raise IncompleteExportError(f"{export_dir}: manifest lists no models {HEAD_NAMES}; {reexport_hint(export_dir)}")
    for name in HEAD_NAMES:
        entry = models[name]
        if entry is None:
            if name != "motion":
                raise IncompleteExportError(f"{export_dir}: the {name} model is missing from the manifest")
            continue
        for fname, meta in entry["files"].items():
            path = export_dir / fname
            try:
                size = path.stat().st_size
            except FileNotFoundError as exc:
                raise IncompleteExportError(
                    f"{export_dir}: {fname} (part of the {name} model) is missing; an .onnx and its "
                    f".onnx.data travel together; {reexport_hint(export_dir)}"
                ) from exc
            if size != meta["bytes"]:
                raise IncompleteExportError(
                    f"{path}: {size} bytes, the manifest says {meta['bytes']}; {reexport_hint(export_dir)}"
                )
            if verify_digests and _digest_once(path) != meta["sha256"]:
                raise IncompleteExportError(f"{path}: sha256 differs from the manifest; {reexport_hint(export_dir)}")
    return m
