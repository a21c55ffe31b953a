"""int8 heads: ``fourrc heads --cache DIR --int8`` of the default (shipped, trained) model, its
error against the fp32 heads on latents not used for calibration, and a live int8 server.

The error bounds are the product's (median over pixels): depth relative error <= 1 %, ΔP error
<= 1 % of the scene scale (median distance of the fp32 points from the reference camera).  The
latents are the model's own, stored through fp16 as served: a synthetic scene other than the
calibration one, and a real video.
"""

from __future__ import annotations

import argparse
import os

import httpx
import numpy as np
import onnx
import pytest
from live_server import LiveServer
from support import ROOT, msgpack_arrays, wait_status, write_synthetic_video

pytestmark = pytest.mark.slow

HELD_OUT_SCENE = 11  # neither the calibration scene nor the export's own check scene


@pytest.fixture(scope="module")
def default_model():
    from fourrc.model.default import load_default_model

    return load_default_model()


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    env = os.environ.get("FOURRC_TEST_ONNX_CACHE_DIR")
    return ROOT / env if env else tmp_path_factory.mktemp("onnx")  # ROOT / an absolute path is that path


@pytest.fixture(scope="module")
def int8_export(cache_dir, default_model):
    """The CLI's own parser and run (the subcommand's name is the top-level CLI's business)."""
    from fourrc.export import cli

    parser = argparse.ArgumentParser()
    cli.add_arguments(parser)
    assert cli.run(parser.parse_args(["--cache", str(cache_dir), "--int8"])) == 0
    _, info = default_model
    from fourrc.export.exporter import cache_key

    return cache_dir / cache_key(info.hash, int8=True), cache_dir / cache_key(info.hash)


def test_manifest_records_int8_and_its_error(int8_export):
    from fourrc.export import check_export
    from fourrc.export.quantize import DEPTH_BOUND, MOTION_BOUND

    int8_dir, fp32_dir = int8_export
    m = check_export(int8_dir, int8=True)
    assert m["options"] == {"fp16": False, "int8": True}
    q = m["quantization"]
    assert set(q["methods"]) == {"geometry", "geometry_scaled", "camera", "motion"} and q["methods"]["camera"] == "fp32"
    assert q["error_vs_fp32"]["depth_median_rel"] <= DEPTH_BOUND
    assert 0 < q["error_vs_fp32"]["scaled_depth_median_rel"] <= DEPTH_BOUND
    assert q["error_vs_fp32"]["motion_median_of_scene"] <= MOTION_BOUND
    assert q["within_bounds"] is True
    with pytest.raises(Exception, match="int8"):
        check_export(fp32_dir, int8=True)  # the fp32 export is not taken for an int8 one
    geometry = {n.op_type for n in onnx.load(str(int8_dir / "geometry.onnx")).graph.node}
    scaled = {n.op_type for n in onnx.load(str(int8_dir / "geometry_scaled.onnx")).graph.node}
    assert {"QuantizeLinear", "DequantizeLinear", "Conv"} <= scaled
    motion = {n.op_type for n in onnx.load(str(int8_dir / "motion.onnx")).graph.node}
    assert {"QuantizeLinear", "DequantizeLinear", "Conv"} <= geometry  # static QDQ convs
    assert "MatMulInteger" in motion and "DynamicQuantizeLinear" in motion  # dynamic MatMuls
    assert {"QuantizeLinear", "DequantizeLinear"} <= motion  # and static QDQ DPT convs
    from fourrc.export.quantize import output_convs

    kept = output_convs(fp32_dir / "motion.onnx")
    assert kept, "the motion DPT has full-resolution output convs"
    graph = onnx.load(str(int8_dir / "motion.onnx")).graph
    dequantized = {o for n in graph.node if n.op_type == "DequantizeLinear" for o in n.output}
    convs = {n.name: n for n in graph.node if n.op_type == "Conv"}
    for name in kept:  # fp32 weights and input: no DequantizeLinear feeds them
        assert name in convs and not set(convs[name].input) & dequantized, name
    assert any(set(n.input) & dequantized for n in convs.values())  # the other convs are int8
    assert (int8_dir / "camera.onnx").read_bytes() == (fp32_dir / "camera.onnx").read_bytes()


def _held_out_latents(model, source):
    from fourrc.export.quantize import scene_latents, video_latents

    if source == "synthetic":
        return scene_latents(model, HELD_OUT_SCENE)
    return video_latents(model, ROOT / "tests" / "data" / "bikes.mp4")


@pytest.mark.parametrize("source", ["synthetic", "bikes.mp4"])
def test_error_within_bounds_on_held_out_latents(int8_export, default_model, source):
    from fourrc.export.quantize import DEPTH_BOUND, MOTION_BOUND, measure_error

    int8_dir, fp32_dir = int8_export
    model, _ = default_model
    err = measure_error(fp32_dir, int8_dir, _held_out_latents(model, source))
    assert err["depth_median_rel"] <= DEPTH_BOUND, err
    assert err["scaled_depth_median_rel"] <= DEPTH_BOUND, err
    assert err["motion_median_of_scene"] <= MOTION_BOUND, err
    # ΔP itself survives int8, not only the bound: this model's ΔP is ~1e-4 of the scene, so a
    # head that rounded it to zero would still pass the scene-scale bound above.
    assert err["motion_median_of_scene"] <= 0.05 * err["motion_fp32_median_of_scene"], err
    assert err["depth_median_rel"] > 0  # it really is another model (not the fp32 one twice)


def test_live_int8_server_answers_a_query(int8_export, cache_dir, tmp_path):
    video = write_synthetic_video(tmp_path / "scene.mp4", frames=4)
    env = {"FOURRC_HEAD_PRECISION": "int8"}
    with LiveServer(tmp_path / "server", env=env, onnx_cache_dir=cache_dir) as server:
        with httpx.Client(base_url=server.url, timeout=60) as http:
            assert http.get("/model").json()["head_precision"] == "int8"
            r = http.post("/videos", content=video.read_bytes(), headers={"Content-Type": "video/mp4"})
            assert r.status_code in (200, 201, 202), r.text
            vid = r.json()["id"]
            wait_status(http, vid, ("ready",), 300)
            r = http.get(
                "/query",
                params={"video_id": vid, "source": 1, "target": 3, "fields": "depth,motion"},
                headers={"Accept": "application/msgpack"},
            )
            assert r.status_code == 200, r.text
            f = msgpack_arrays(r)["fields"]
            assert f["depth"].ndim == 2 and np.isfinite(f["depth"]).all() and (f["depth"] > 0).all()
            assert f["motion"].shape == (*f["depth"].shape, 3) and np.isfinite(f["motion"]).all()


def test_int8_and_fp16_exclude_each_other(tmp_path):
    from fourrc.export import cli
    from fourrc.export.exporter import ensure_export
    from fourrc.export.manifest import ExportError

    parser = argparse.ArgumentParser()
    cli.add_arguments(parser)
    with pytest.raises(ValueError, match="exclude each other"):  # before any model loads
        cli.run(parser.parse_args(["--cache", str(tmp_path), "--int8", "--fp16"]))
    with pytest.raises(ExportError, match="exclude each other"):
        ensure_export(None, None, tmp_path, fp16=True, int8=True)
