"""The manifest (contents, reproducibility), the export cache (reuse, atomic publish, lost races)
and the geometry-only (DA3-style) checkpoint exported with ``fourrc heads``."""

from __future__ import annotations

import json
import logging
import os
import shutil
import stat
import tempfile
from pathlib import Path

import numpy as np
import onnxruntime
import pytest
import torch

from fourrc.export import ensure_export, load_heads, read_manifest
from fourrc.export.exporter import TOLERANCE_FP32, cache_key, publish_export
from fourrc.export.manifest import MANIFEST_NAME, IncompleteExportError, StaleExportError, check_export

pytestmark = pytest.mark.slow


def _snapshot(folder):
    return {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in sorted(folder.iterdir())}


def test_manifest_contents(fp32_export, tiny_model):
    _, info = tiny_model
    m = read_manifest(fp32_export)
    assert m["format_version"] == 5
    assert m["checkpoint"]["hash"] == info.hash and m["checkpoint"]["preset"] == "tiny"
    assert m["exporter"] == "dynamo" and m["opset"] == 20
    assert m["versions"]["torch"] == torch.__version__
    assert m["versions"]["onnxruntime"] == onnxruntime.__version__
    assert set(m["versions"]) >= {"torch", "onnx", "onnxruntime", "onnxscript"}
    assert m["options"] == {"fp16": False}
    assert m["heads"] == ["camera", "geometry", "geometry_scaled", "motion"] and m["absent"] == {}
    assert m["per_shape"] is False
    assert m["dims"]["h"]["min"] == 3 and m["dims"]["batch"]["min"] == 1
    assert m["dims"]["Ho"]["min"] == m["dims"]["Wo"]["min"] == 2 and m["dims"]["Ho"]["divisors"] == [2, 4]

    geo, cam, mot = (m["models"][k] for k in ("geometry", "camera", "motion"))
    assert geo["inputs"] == [
        {"name": "patch_tokens", "dtype": "float32", "shape": ["batch", 4, "h", "w", 384]},
        {"name": "camera_token", "dtype": "float32", "shape": ["batch", 384]},
    ]
    shapes = {o["name"]: o["shape"] for o in geo["outputs"]}
    assert shapes == {
        "depth": ["batch", "14*h", "14*w"],
        "depth_conf": ["batch", "14*h", "14*w"],
        "rays": ["batch", "8*h", "8*w", 6],
        "ray_conf": ["batch", "8*h", "8*w"],
        "extrinsics": ["batch", 3, 4],
        "intrinsics": ["batch", 3, 3],
        "points": ["batch", "14*h", "14*w", 3],
    }
    # the scaled graph: the output size is the shape of output_grid, every map at (Ho, Wo)
    scaled = m["models"]["geometry_scaled"]
    assert scaled["inputs"] == geo["inputs"] + [
        {"name": "output_grid", "dtype": "uint8", "shape": ["batch", "Ho", "Wo"]}
    ]
    assert {o["name"]: o["shape"] for o in scaled["outputs"]} == {
        "depth": ["batch", "Ho", "Wo"],
        "depth_conf": ["batch", "Ho", "Wo"],
        "rays": ["batch", "Ho", "Wo", 6],
        "ray_conf": ["batch", "Ho", "Wo"],
        "extrinsics": ["batch", 3, 4],
        "intrinsics": ["batch", 3, 3],
        "points": ["batch", "Ho", "Wo", 3],
    }
    assert [s["divisor"] for s in scaled["parity"]["shapes"]] == [2, 4, 2, 4]  # each scale at each grid
    assert "pixels of the (Ho, Wo) grid" in scaled["notes"]["intrinsics"]
    assert cam["inputs"][1] == {"name": "image_size", "dtype": "int64", "shape": [2]}
    assert "image_size" in cam["notes"]
    assert [i["shape"] for i in mot["inputs"]] == [["batch", 4, "h", "w", 384]] * 2 + [["batch", 4, 384]]
    assert {o["name"]: o["shape"] for o in mot["outputs"]} == {
        "motion": ["batch", "14*h", "14*w", 3],
        "motion_conf": ["batch", "14*h", "14*w"],
    }

    for name, entry in m["models"].items():
        par = entry["parity"]
        assert (par["atol"], par["rtol"]) == TOLERANCE_FP32
        assert 0 < par["worst_ratio"] <= 1, name
        assert set(par["max_abs_err"]) == {o["name"] for o in entry["outputs"]}
        # points of the random heads reach ~100 (the scaled graph's check draws them): 1e-4 of that
        assert all(0 <= e < 1e-2 for e in par["max_abs_err"].values()), par
        # One self-contained file per model (tiny: far below 2 GB), listed with size and digest.
        assert list(entry["files"]) == [entry["file"]] == [f"{name}.onnx"]
    check_export(fp32_export, info.hash, verify_digests=True)
    # No machine paths, no timestamps.
    text = (fp32_export / MANIFEST_NAME).read_text()
    assert str(fp32_export.parent) not in text and os.path.expanduser("~") + "/" not in text


def test_ensure_export_reuses_the_cache(fp32_export, export_cache, tiny_model):
    model, info = tiny_model
    assert fp32_export == export_cache / info.hash
    before = _snapshot(fp32_export)
    assert ensure_export(model, info, export_cache) == fp32_export
    assert _snapshot(fp32_export) == before  # nothing rewritten
    assert not [p for p in export_cache.iterdir() if ".tmp-" in p.name]  # no leftovers


def test_fp16_cache_entry(fp16_export, export_cache, tiny_model):
    _, info = tiny_model
    assert fp16_export == export_cache / cache_key(info.hash, fp16=True) == export_cache / f"{info.hash}-fp16"
    m = check_export(fp16_export, info.hash, fp16=True)
    assert m["options"] == {"fp16": True}
    assert "fp16" in m["models"]["geometry"]["precision"] and m["models"]["camera"]["precision"] == "fp32"
    assert m["models"]["geometry"]["parity"]["worst_ratio"] <= 1


def test_publish_when_another_process_won(fp32_export, tmp_path, tiny_model):
    """Two processes exported the same checkpoint; the loser's rename fails on the non-empty
    final folder and it uses the winner's export instead of failing."""
    _, info = tiny_model
    final = tmp_path / info.hash
    shutil.copytree(fp32_export, final)
    before = _snapshot(final)
    loser = tmp_path / f".{info.hash}.tmp-1"
    shutil.copytree(fp32_export, loser)
    assert publish_export(loser, final, info.hash, fp16=False) == final
    assert not loser.exists()
    assert _snapshot(final) == before


def test_publish_replaces_a_broken_entry(fp32_export, tmp_path, tiny_model):
    _, info = tiny_model
    final = tmp_path / info.hash
    shutil.copytree(fp32_export, final)
    (final / "motion.onnx").unlink()
    fresh = tmp_path / f".{info.hash}.tmp-2"
    shutil.copytree(fp32_export, fresh)
    assert publish_export(fresh, final, info.hash, fp16=False) == final
    check_export(final, info.hash)
    assert sorted(p.name for p in tmp_path.iterdir()) == [info.hash]  # the broken one is gone


# ---------------------------------------------------------------------------- DA3-style model


def test_geometry_only_checkpoint_exports_geometry_and_camera(da3_export, da3_checkpoint, make_latents):
    _, model, info = da3_checkpoint
    assert model.motion_head is None
    m = read_manifest(da3_export)
    assert m["checkpoint"]["hash"] == info.hash
    assert m["heads"] == ["camera", "geometry", "geometry_scaled"]
    assert m["models"]["motion"] is None and "motion head" in m["absent"]["motion"]
    assert sorted(p.name for p in da3_export.iterdir()) == [
        "camera.onnx",
        "geometry.onnx",
        "geometry_scaled.onnx",
        MANIFEST_NAME,
    ]
    heads = load_heads(da3_export, checkpoint_hash=info.hash, threads=2)
    assert heads.motion is None and not heads.has_motion
    lat = make_latents(3, 5, 3, seed=5)
    got = heads.geometry.run({"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]})
    with torch.inference_mode():
        ref = model.geometry_head(torch.from_numpy(lat["patch_tokens"]), torch.from_numpy(lat["camera_token"]))
    for k, v in ref.items():
        np.testing.assert_allclose(got[k], v.numpy(), atol=1e-4, rtol=1e-3, err_msg=k)


def test_manifest_identical_across_two_exports(da3_export, da3_checkpoint, tmp_path):
    """``fourrc heads --out`` and a second, independent export of the same checkpoint
    (``fourrc heads --cache``, i.e. ``ensure_export``) agree byte for byte: manifest, hence every
    model file's sha256, and the files themselves.  A second ``--cache`` run reuses the entry."""
    from fourrc.cli import main

    path, _, info = da3_checkpoint
    cache = tmp_path / "cache"
    # what a process killed mid-export leaves (SIGTERM during a first start): removed under the
    # lock; another key's temporary folder may be a live export and stays
    for leftover in (f".{info.hash}.tmp-dead", f".{info.hash}-fp16.tmp-live"):
        (cache / leftover).mkdir(parents=True)
        (cache / leftover / "geometry.onnx").write_bytes(b"half")
    logger, said = logging.getLogger("fourrc.export"), []
    handler = logging.Handler(logging.INFO)
    handler.emit = lambda record: said.append(record.getMessage())
    logger.addHandler(handler)
    level = logger.level
    logger.setLevel(logging.INFO)
    try:
        assert main(["heads", "--checkpoint", str(path), "--cache", str(cache)]) == 0
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
    # a first start says what it is doing before the minute it takes: once, then before each graph
    assert said[0].startswith(f"no ONNX heads for checkpoint {info.hash[:12]} in {cache}: exporting them once")
    assert [m for m in said if m.startswith("exporting ")] == [
        "exporting geometry.onnx (1 of 3) ...",
        "exporting geometry_scaled.onnx (2 of 3) ...",
        "exporting camera.onnx (3 of 3) ...",
    ]
    assert not (cache / f".{info.hash}.tmp-dead").exists() and (cache / f".{info.hash}-fp16.tmp-live").exists()
    again = cache / info.hash
    assert (again / MANIFEST_NAME).read_bytes() == (da3_export / MANIFEST_NAME).read_bytes()
    for name in ("geometry.onnx", "geometry_scaled.onnx", "camera.onnx"):
        assert (again / name).read_bytes() == (da3_export / name).read_bytes()
    before = _snapshot(again)
    assert main(["heads", "--checkpoint", str(path), "--cache", str(cache)]) == 0
    assert _snapshot(again) == before


def test_cli_refuses_to_overwrite_a_foreign_folder(tmp_path, da3_checkpoint, capsys):
    from fourrc.cli import main

    path, _, _ = da3_checkpoint
    out = tmp_path / "busy"
    out.mkdir()
    (out / "notes.txt").write_text("not an export")
    assert main(["heads", "--checkpoint", str(path), "--out", str(out)]) == 2
    assert "not an export folder" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]


# ---------------------------------------------------------------------------- review findings


def _copy(export_dir, tmp_path, name="copy"):
    out = tmp_path / name
    shutil.copytree(export_dir, out)
    return out


def test_a_file_of_the_right_size_and_other_weights_is_refused(fp32_export, tmp_path, tiny_model):
    """Two exports of one preset from different checkpoints have files of the same size: only the
    sha256 tells a mixed-up folder from the real one, and load_heads and the cache check it."""
    _, info = tiny_model
    mixed = _copy(fp32_export, tmp_path)
    blob = bytearray((mixed / "camera.onnx").read_bytes())
    blob[-1] ^= 0xFF  # same size, other bytes
    (mixed / "camera.onnx").write_bytes(bytes(blob))
    with pytest.raises(IncompleteExportError, match="sha256"):
        load_heads(mixed, checkpoint_hash=info.hash, threads=1, warmup=False)
    assert check_export(mixed, info.hash, verify_digests=False)  # the size check alone passes


def test_the_cache_does_not_reuse_an_export_of_another_fourrc_or_opset(fp32_export, tmp_path, tiny_model):
    from fourrc.export.exporter import _valid, made_by

    _, info = tiny_model
    assert _valid(fp32_export, info.hash, False)
    older = _copy(fp32_export, tmp_path, "older")
    m = json.loads((older / MANIFEST_NAME).read_text())
    m["versions"]["fourrc"] = "0.0.1"
    (older / MANIFEST_NAME).write_text(json.dumps(m))
    assert not _valid(older, info.hash, False)
    with pytest.raises(StaleExportError, match="fourrc 0.0.1"):
        check_export(older, info.hash, made_by=made_by())
    assert not _valid(fp32_export, info.hash, False, opset=21)


def test_an_export_of_the_format_before_the_scaled_head_is_not_reused(fp32_export, tmp_path, tiny_model):
    """A cache entry of format 1 (no geometry_scaled.onnx) is stale: ensure_export makes it again
    (as for another fourrc) instead of the server loading heads without the scaled one."""
    from fourrc.export.exporter import _valid

    _, info = tiny_model
    old = _copy(fp32_export, tmp_path, "format1")
    m = json.loads((old / MANIFEST_NAME).read_text())
    m["format_version"] = 1
    del m["models"]["geometry_scaled"]
    (old / "geometry_scaled.onnx").unlink()
    (old / MANIFEST_NAME).write_text(json.dumps(m))
    with pytest.raises(StaleExportError, match="format version 1"):
        check_export(old, info.hash)
    assert not _valid(old, info.hash, False)


@pytest.mark.parametrize(
    "damage",
    [
        lambda m: m.update(checkpoint="abc"),
        lambda m: m["models"]["geometry"].pop("files"),
        lambda m: m["models"]["camera"]["files"]["camera.onnx"].pop("bytes"),
        lambda m: m.update(models=[1, 2]),
    ],
)
def test_a_malformed_manifest_is_an_incomplete_export_not_a_crash(damage, fp32_export, tmp_path, tiny_model):
    """A malformed manifest raised AttributeError/KeyError/TypeError, which the cache did not
    catch: server start-up crashed instead of exporting again."""
    from fourrc.export.exporter import _valid

    _, info = tiny_model
    broken = _copy(fp32_export, tmp_path)
    m = json.loads((broken / MANIFEST_NAME).read_text())
    damage(m)
    (broken / MANIFEST_NAME).write_text(json.dumps(m))
    with pytest.raises(IncompleteExportError):
        check_export(broken, info.hash)
    assert not _valid(broken, info.hash, False)


def test_published_exports_are_readable_by_others(fp32_export, tmp_path, tiny_model):
    """mkdtemp makes 0700 folders: an export renamed into place as is could not be read by an
    image run under another UID or a shared cache."""
    _, info = tiny_model
    tmp = Path(tempfile.mkdtemp(dir=tmp_path))
    for f in fp32_export.iterdir():
        shutil.copy(f, tmp / f.name)
    final = publish_export(tmp, tmp_path / info.hash, info.hash, fp16=False)
    assert stat.S_IMODE(final.stat().st_mode) == 0o755


@pytest.mark.parametrize("opset", ["17", "99"])
def test_an_opset_the_exporter_cannot_write_is_refused_at_once(opset, tmp_path, capsys):
    from fourrc.cli import main

    assert main(["heads", "--out", str(tmp_path / "x"), "--opset", opset]) == 2
    err = capsys.readouterr().err
    assert "--opset must be in [18," in err and "Traceback" not in err
