"""ONNX Runtime vs PyTorch eager on the same latents: every output of every head, two patch grids
(neither is the export grid 3x5) and batch sizes 1 and 3."""

from __future__ import annotations

import numpy as np
import onnx
import pytest
import torch

from fourrc.export import TOLERANCE_FP16, TOLERANCE_FP32

pytestmark = pytest.mark.slow

GRIDS = [(4, 6), (5, 3)]
BATCHES = [1, 3]
ATOL, RTOL = TOLERANCE_FP32
assert (ATOL, RTOL) == (1e-4, 1e-3)


def _eager_geometry(model, lat):
    with torch.inference_mode():
        out = model.geometry_head(torch.from_numpy(lat["patch_tokens"]), torch.from_numpy(lat["camera_token"]))
    return {k: v.numpy() for k, v in out.items()}


def _eager_motion(model, lat):
    with torch.inference_mode():
        out = model.motion_head(
            torch.from_numpy(lat["patch_tokens"]),
            torch.from_numpy(lat["target_tokens"]),
            torch.from_numpy(lat["target_time_token"]),
        )
    return {k: v.numpy() for k, v in out.items()}


def _motion_feeds(lat):
    return {
        "source_tokens": lat["patch_tokens"],
        "target_tokens": lat["target_tokens"],
        "target_time_token": lat["target_time_token"],
    }


def _assert_close(got: dict, ref: dict, names, atol, rtol, where: str):
    for name in names:
        g, r = got[name], ref[name]
        assert g.shape == r.shape, (where, name, g.shape, r.shape)
        assert g.dtype == np.float32, (where, name, g.dtype)
        assert np.isfinite(r).all(), (where, name, "eager output not finite: the test weights are broken")
        np.testing.assert_allclose(g, r, atol=atol, rtol=rtol, err_msg=f"{where}: {name}")


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("grid", GRIDS)
def test_geometry_matches_eager(heads, tiny_model, make_latents, grid, batch):
    latents = make_latents
    model, _ = tiny_model
    h, w = grid
    lat = latents(batch, h, w, seed=10 * h + w + batch)
    ref = _eager_geometry(model, lat)
    got = heads.geometry.run({"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]})
    assert set(got) == set(ref) == {"depth", "depth_conf", "rays", "ray_conf", "extrinsics", "intrinsics", "points"}
    assert got["depth"].shape == (batch, 14 * h, 14 * w)
    assert got["rays"].shape == (batch, 8 * h, 8 * w, 6)
    assert got["points"].shape == (batch, 14 * h, 14 * w, 3)
    _assert_close(got, ref, ref, ATOL, RTOL, f"geometry b={batch} grid={grid}")
    # The tolerance is meaningful only for non-trivial outputs (not all ~0 or constant).
    for name in ("depth", "rays", "points"):
        assert np.abs(ref[name]).max() > 0.5 and ref[name].std() > 1e-2, name


@pytest.mark.parametrize("divisor", [2, 4])
@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("grid", GRIDS)
def test_scaled_geometry_matches_eager_scaled(heads, tiny_model, make_latents, grid, batch, divisor):
    """geometry_scaled.onnx at scale 1/k equals the eager head with out_size (H // k, W // k), and
    its cameras are geometry.onnx's, the intrinsics moved to the grid's pixels."""
    from fourrc.export import output_grid
    from fourrc.model.geometry import intrinsics_of_grid

    model, _ = tiny_model
    h, w = grid
    H, W = 14 * h, 14 * w
    size = (H // divisor, W // divisor)
    lat = make_latents(batch, h, w, seed=400 + 10 * h + w + batch + divisor)
    tokens, cam = torch.from_numpy(lat["patch_tokens"]), torch.from_numpy(lat["camera_token"])
    with torch.inference_mode():
        ref = {k: v.numpy() for k, v in model.geometry_head(tokens, cam, out_size=size).items()}
    feeds = {"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]}
    got = heads.geometry_scaled.run({**feeds, "output_grid": output_grid(batch, h, w, divisor)})
    assert got["depth"].shape == got["depth_conf"].shape == got["ray_conf"].shape == (batch, *size)
    assert got["rays"].shape == (batch, *size, 6) and got["points"].shape == (batch, *size, 3)
    _assert_close(got, ref, ref, ATOL, RTOL, f"scaled geometry 1/{divisor} b={batch} grid={grid}")
    for name in ("depth", "rays", "points"):
        assert np.abs(ref[name]).max() > 0.5 and ref[name].std() > 1e-2, name
    full = heads.geometry.run(feeds)
    np.testing.assert_allclose(got["extrinsics"], full["extrinsics"], atol=ATOL, rtol=RTOL)
    K_s = intrinsics_of_grid(torch.from_numpy(full["intrinsics"]), (H, W), size).numpy()
    np.testing.assert_allclose(got["intrinsics"], K_s, atol=ATOL, rtol=RTOL)
    assert got["intrinsics"][0, 0, 0] < full["intrinsics"][0, 0, 0] / (divisor - 0.5)  # really rescaled


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("grid", GRIDS)
def test_motion_matches_eager(heads, tiny_model, make_latents, grid, batch):
    latents = make_latents
    model, _ = tiny_model
    h, w = grid
    lat = latents(batch, h, w, seed=100 + 10 * h + w + batch)
    ref = _eager_motion(model, lat)
    got = heads.motion.run(_motion_feeds(lat))
    assert got["motion"].shape == (batch, 14 * h, 14 * w, 3)
    assert got["motion_conf"].shape == (batch, 14 * h, 14 * w)
    _assert_close(got, ref, ("motion", "motion_conf"), ATOL, RTOL, f"motion b={batch} grid={grid}")
    assert np.abs(ref["motion"]).max() > 0.1 and ref["motion"].std() > 1e-2


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("grid", GRIDS)
def test_camera_matches_eager_and_geometry(heads, tiny_model, make_latents, grid, batch):
    latents = make_latents
    from fourrc.model.geometry import pose_encoding_to_extri_intri

    model, _ = tiny_model
    h, w = grid
    lat = latents(batch, h, w, seed=200 + 10 * h + w + batch)
    H, W = 14 * h, 14 * w
    with torch.inference_mode():
        ext, ixt = pose_encoding_to_extri_intri(
            model.geometry_head.camera(torch.from_numpy(lat["camera_token"])), (H, W)
        )
    got = heads.camera.run({"camera_token": lat["camera_token"], "image_size": np.array([H, W], np.int64)})
    _assert_close(
        got,
        {"extrinsics": ext.numpy(), "intrinsics": ixt.numpy()},
        ("extrinsics", "intrinsics"),
        ATOL,
        RTOL,
        f"camera b={batch} grid={grid}",
    )
    # The principal point is the image centre: image_size really reaches the intrinsics.
    np.testing.assert_allclose(got["intrinsics"][:, 0, 2], W / 2)
    np.testing.assert_allclose(got["intrinsics"][:, 1, 2], H / 2)
    # camera.onnx reads only the camera tokens and must agree with geometry.onnx.
    geo = heads.geometry.run({"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]})
    for name in ("extrinsics", "intrinsics"):
        np.testing.assert_allclose(got[name], geo[name], atol=ATOL, rtol=RTOL)


def test_time_conditioning_is_live(heads, make_latents):
    latents = make_latents
    """The motion field depends on the target time token (AdaLN path) and on the target tokens
    (cross-attention): both paths survive in the graph with the randomised gates."""
    lat = latents(1, 4, 6, seed=7)
    base = heads.motion.run(_motion_feeds(lat))["motion"]
    other_time = dict(lat, target_time_token=latents(1, 4, 6, seed=8)["target_time_token"])
    other_target = dict(lat, target_tokens=latents(1, 4, 6, seed=9)["target_tokens"])
    scale = np.abs(base).mean()
    assert np.abs(heads.motion.run(_motion_feeds(other_time))["motion"] - base).mean() > 0.05 * scale
    assert np.abs(heads.motion.run(_motion_feeds(other_target))["motion"] - base).mean() > 0.05 * scale


def test_parity_on_encoder_latents(heads, tiny_model):
    """Real encoder outputs (the statistics the heads see in serving), stored and read back as the
    server does: fp16 records, fed as fp16 arrays (the session casts them to fp32)."""
    from fourrc.model.latent import FrameLatent

    model, _ = tiny_model
    gen = torch.Generator().manual_seed(3)
    images = torch.randn(3, 3, 14 * 4, 14 * 6, generator=gen)
    latent = model.encode(images, torch.tensor([0.0, 0.5, 1.0]))
    frames = [FrameLatent.from_bytes(f.to_bytes(dtype="float16")) for f in latent.split()]
    patch = np.stack([f.patch_tokens for f in frames])  # (3, 4, 4, 6, 2C) float16
    cam = np.stack([f.camera_token for f in frames])
    tt = np.stack([f.time_token for f in frames])
    assert patch.dtype == np.float16
    lat = {
        "patch_tokens": patch.astype(np.float32),
        "camera_token": cam.astype(np.float32),
        "target_tokens": patch[::-1].astype(np.float32),
        "target_time_token": tt[::-1].astype(np.float32),
    }
    geo = heads.geometry.run({"patch_tokens": patch, "camera_token": cam})
    _assert_close(geo, _eager_geometry(model, lat), geo, ATOL, RTOL, "geometry on encoder latents")
    mot = heads.motion.run(
        {"source_tokens": patch, "target_tokens": patch[::-1].copy(), "target_time_token": tt[::-1].copy()}
    )
    _assert_close(mot, _eager_motion(model, lat), mot, ATOL, RTOL, "motion on encoder latents")


# ---------------------------------------------------------------------------------------- fp16


def test_fp16_export_is_half_precision_inside(fp16_export):
    m = onnx.load(str(fp16_export / "geometry.onnx"))
    dtypes = {i.data_type for i in m.graph.initializer if len(i.dims) == 4}  # conv kernels
    assert dtypes == {onnx.TensorProto.FLOAT16}
    # ... with fp32 at the interface.
    assert all(v.type.tensor_type.elem_type == onnx.TensorProto.FLOAT for v in [*m.graph.input, *m.graph.output])
    mm = onnx.load(str(fp16_export / "motion.onnx"))
    assert onnx.TensorProto.FLOAT16 in {i.data_type for i in mm.graph.initializer if len(i.dims) == 2}


@pytest.mark.parametrize("batch", BATCHES)
@pytest.mark.parametrize("grid", GRIDS)
def test_fp16_matches_eager_within_its_bound(heads16, tiny_model, make_latents, grid, batch):
    latents = make_latents
    model, _ = tiny_model
    assert heads16.manifest["options"]["fp16"] is True
    atol, rtol = TOLERANCE_FP16
    h, w = grid
    lat = latents(batch, h, w, seed=300 + 10 * h + w + batch)
    geo = heads16.geometry.run({"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]})
    ref = _eager_geometry(model, lat)
    _assert_close(geo, ref, geo, atol, rtol, f"fp16 geometry b={batch} grid={grid}")
    # fp16 really changes the numbers (else this test would not test the fp16 path).
    assert np.abs(geo["depth"] - ref["depth"]).max() > 1e-6
    mot = heads16.motion.run(_motion_feeds(lat))
    _assert_close(mot, _eager_motion(model, lat), mot, atol, rtol, f"fp16 motion b={batch} grid={grid}")
    cam = heads16.camera.run({"camera_token": lat["camera_token"], "image_size": np.array([14 * h, 14 * w], np.int64)})
    _assert_close(cam, ref, cam, ATOL, RTOL, "fp16 export's camera (fp32)")


def test_dpt_x2_upsamplings_run_in_the_blocked_layout(fp32_export, tmp_path):
    """The fusion chains' constant x2 resizes become ONNX Runtime's NCHWc ``Upsample`` (the fast
    path; a Resize to a computed size stays a plain Resize): refinenet1..3 of both DualDPT chains
    in geometry, of the track DPT in motion."""
    import onnxruntime as ort

    for name, expected in (("geometry", 6), ("motion", 3)):
        so = ort.SessionOptions()
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.optimized_model_filepath = str(tmp_path / f"{name}.optimized.onnx")
        ort.InferenceSession(str(fp32_export / f"{name}.onnx"), so, providers=["CPUExecutionProvider"])
        nodes = onnx.load(so.optimized_model_filepath).graph.node
        blocked = [n for n in nodes if n.op_type == "Upsample" and n.domain == "com.microsoft.nchwc"]
        assert len(blocked) == expected, (name, sorted({(n.op_type, n.domain) for n in nodes}))
