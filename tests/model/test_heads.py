"""Geometry head: DPT blocks, UV embedding, DualDPT (DA3 names / shared aux LayerNorm), camera
decoder, GeometryHead outputs; optional bit-level parity with the DA3 reference package."""

from __future__ import annotations

import math
import subprocess
import textwrap
from pathlib import Path

import pytest
import torch

from fourrc.model import geometry as G
from fourrc.model.heads.camera import CameraDecoder
from fourrc.model.heads.dpt import create_uv_grid, position_grid_to_embed
from fourrc.model.heads.dual_dpt import DualDPT
from fourrc.model.heads.geometry_head import GeometryHead

torch.set_num_threads(2)

ROOT = Path(__file__).resolve().parents[2]
DA3_PYTHON = ROOT / ".cache" / "da3-venv" / "bin" / "python"

# tiny preset: C = 192, 2C = 384, DPT features 32, out_channels (24, 48, 96, 192)
DIM, FEAT, OUT = 384, 32, (24, 48, 96, 192)


@pytest.fixture(scope="module")
def head() -> GeometryHead:
    torch.manual_seed(0)
    return GeometryHead(DIM, FEAT, OUT).eval()


def _inputs(B: int, h: int, w: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    return torch.randn(B, 4, h, w, DIM, generator=g), torch.randn(B, DIM, generator=g)


# ---------------------------------------------------------------------------------- UV embedding


def test_uv_grid_matches_the_spec_formula():
    # width 3, height 2, aspect 1.5: span_x = 1.5/sqrt(3.25), span_y = 1/sqrt(3.25);
    # x = ±span_x·(w−1)/w and 0, y = ±span_y·(h−1)/h
    grid = create_uv_grid(3, 2, aspect_ratio=1.5)
    assert grid.shape == (2, 3, 2)  # (height, width, (x, y))
    sx, sy = 1.5 / math.sqrt(3.25), 1.0 / math.sqrt(3.25)
    xs = torch.tensor([-sx * 2 / 3, 0.0, sx * 2 / 3])
    ys = torch.tensor([-sy / 2, sy / 2])
    torch.testing.assert_close(grid[..., 0], xs[None].expand(2, 3))
    torch.testing.assert_close(grid[..., 1], ys[:, None].expand(2, 3))
    # equal to DA3's linspace construction on a larger non-square grid
    w, h, a = 40, 24, 40 / 24
    diag = math.sqrt(a * a + 1)
    lx = torch.linspace(-a / diag * (w - 1) / w, a / diag * (w - 1) / w, w)
    ly = torch.linspace(-1 / diag * (h - 1) / h, 1 / diag * (h - 1) / h, h)
    ref = torch.stack(torch.meshgrid(lx, ly, indexing="xy"), dim=-1)
    torch.testing.assert_close(create_uv_grid(w, h, aspect_ratio=a), ref, atol=1e-6, rtol=0)


def test_sincos_embedding_channel_layout():
    # D = 8: per coordinate D/2 = 4 channels [sin(p ω0), sin(p ω1), cos(p ω0), cos(p ω1)],
    # ω_j = 100^(−j/2); x channels first, then y.
    grid = torch.tensor([[[0.3, -0.7]]])
    emb = position_grid_to_embed(grid, 8)[0, 0]
    om = torch.tensor([1.0, 0.1])
    x, y = 0.3, -0.7
    expected = torch.cat([torch.sin(x * om), torch.cos(x * om), torch.sin(y * om), torch.cos(y * om)])
    torch.testing.assert_close(emb, expected)


@pytest.mark.parametrize("dtype", [torch.float32, torch.float16, torch.bfloat16])
@pytest.mark.parametrize("shape", [(32, 56, 72), (24, 7, 9), (64, 3, 5), (8, 1, 1)])
def test_uv_embedding_added_by_axis_equals_the_full_grid_embedding(dtype, shape):
    # add_uv_pos_embed broadcasts the column and row halves; DA3 adds the (h, w, C) embedding of
    # the grid (made in x's dtype).  The two must agree bit for bit, in every dtype.
    from fourrc.model.heads.dpt import add_uv_pos_embed

    C, h, w = shape
    x = torch.randn(2, C, h, w, generator=torch.Generator().manual_seed(C + h)).to(dtype)
    aspect = torch.tensor(252 / 196)
    grid = create_uv_grid(w, h, aspect_ratio=aspect, dtype=dtype)
    full = x + (position_grid_to_embed(grid, C).to(dtype) * 0.1).permute(2, 0, 1)[None]
    assert torch.equal(add_uv_pos_embed(x, aspect), full)


# ---------------------------------------------------------------------------------- DualDPT


@pytest.mark.parametrize("h,w", [(3, 5), (4, 2)])
def test_dualdpt_output_shapes_at_non_square_grids(head, h, w):
    feats, _ = _inputs(2, h, w)
    with torch.no_grad():
        out = head.dpt(feats)
        out_list = head.dpt(list(feats.unbind(1)))  # DA3's form: 4 separate levels
    assert out["depth"].shape == (2, 14 * h, 14 * w)
    assert out["depth_conf"].shape == (2, 14 * h, 14 * w)
    assert out["ray"].shape == (2, 8 * h, 8 * w, 6)
    assert out["ray_conf"].shape == (2, 8 * h, 8 * w)
    assert (out["depth"] > 0).all() and (out["depth_conf"] > 1).all() and (out["ray_conf"] > 1).all()
    for k in out:
        assert out[k].is_contiguous(), k
        torch.testing.assert_close(out[k], out_list[k], atol=0, rtol=0)


def _dualdpt_as_da3(dpt: DualDPT, feats: torch.Tensor) -> dict[str, torch.Tensor]:
    """DualDPT's computation written out from its modules, as it was before ``out_size``
    existed (DA3's): the fusion chain ends at (8h, 8w); depth goes through full resolution."""
    import torch.nn.functional as F

    from fourrc.model.heads.dpt import add_uv_pos_embed, image_aspect_ratio, tokens_to_pyramid

    levels = list(feats.unbind(1))
    h, w = levels[0].shape[1], levels[0].shape[2]
    aspect = image_aspect_ratio(h, w)
    pyr = tokens_to_pyramid(levels, dpt.norm, dpt.projects, dpt.resize_layers, aspect)
    sc = dpt.scratch
    l1, l2, l3, l4 = sc.layer1_rn(pyr[0]), sc.layer2_rn(pyr[1]), sc.layer3_rn(pyr[2]), sc.layer4_rn(pyr[3])

    def chain(sfx):
        r = [getattr(sc, f"refinenet{k}{sfx}") for k in (1, 2, 3, 4)]
        x = r[3](l4, None, size=l3.shape[2:])
        x = r[2](x, l3, size=l2.shape[2:])
        x = r[1](x, l2, size=l1.shape[2:])
        return r[0](x, l1, size=(2 * l1.shape[2], 2 * l1.shape[3]))  # DA3's x2 as a size: (8h, 8w)

    main = F.interpolate(sc.output_conv1(chain("")), size=(14 * h, 14 * w), mode="bilinear", align_corners=True)
    main = sc.output_conv2(add_uv_pos_embed(main, aspect))
    aux = sc.output_conv2_aux[3](add_uv_pos_embed(sc.output_conv1_aux[3](chain("_aux")), aspect)).permute(0, 2, 3, 1)
    return {
        "depth": torch.exp(main[:, 0]),
        "depth_conf": torch.exp(main[:, 1]) + 1.0,
        "ray": aux[..., :6],
        "ray_conf": torch.exp(aux[..., 6]) + 1.0,
    }


def test_dualdpt_without_out_size_is_das_computation_exactly(head):
    feats, _ = _inputs(2, 3, 5, seed=4)
    with torch.no_grad():
        out = head.dpt(feats)
        ref = _dualdpt_as_da3(head.dpt, feats)
    for k in ref:
        torch.testing.assert_close(out[k], ref[k], atol=0, rtol=0)


@pytest.mark.parametrize("divisor", [2, 4])
def test_dualdpt_out_size_runs_its_last_stages_at_that_size(head, divisor):
    h, w = 4, 6
    size = (14 * h // divisor, 14 * w // divisor)
    feats, _ = _inputs(2, h, w, seed=5)
    with torch.no_grad():
        out = head.dpt(feats, out_size=size)
        full = head.dpt(feats)
    assert out["depth"].shape == out["depth_conf"].shape == out["ray_conf"].shape == (2, *size)
    assert out["ray"].shape == (2, *size, 6)
    assert (out["depth"] > 0).all() and (out["depth_conf"] > 1).all() and (out["ray_conf"] > 1).all()
    assert all(v.is_contiguous() for v in out.values())
    # the same scene, coarser: at the grid's corners (where align-corners grids coincide) depth is
    # close to the full-resolution depth, and nowhere identical (it is not a resampled copy)
    corners = (slice(None), [0, 0, -1, -1], [0, -1, 0, -1])
    rel = (out["depth"][corners] - full["depth"][corners]).abs() / full["depth"][corners]
    assert rel.median() < 0.5 and not torch.equal(out["depth"][corners], full["depth"][corners])


def test_dualdpt_out_size_changes_only_refinenet1s_resampling(head):
    """With out_size = (8h, 8w), refinenet1's x2: the ray branch (which stays at that size) is
    today's exactly, so out_size reaches the chain and nothing else moved."""
    h, w = 3, 5
    feats, _ = _inputs(1, h, w, seed=6)
    with torch.no_grad():
        at_ray_size = head.dpt(feats, out_size=(8 * h, 8 * w))
        full = head.dpt(feats)
    torch.testing.assert_close(at_ray_size["ray"], full["ray"], atol=0, rtol=0)
    torch.testing.assert_close(at_ray_size["ray_conf"], full["ray_conf"], atol=0, rtol=0)
    assert at_ray_size["depth"].shape == (1, 8 * h, 8 * w)


def _expected_dualdpt_keys() -> set[str]:
    keys = {"norm.weight", "norm.bias"}
    wb = ("weight", "bias")
    keys |= {f"projects.{k}.{p}" for k in range(4) for p in wb}
    keys |= {f"resize_layers.{k}.{p}" for k in (0, 1, 3) for p in wb}
    keys |= {f"scratch.layer{k}_rn.weight" for k in (1, 2, 3, 4)}
    for sfx in ("", "_aux"):
        for k in (1, 2, 3, 4):
            units = (2,) if k == 4 else (1, 2)
            keys |= {f"scratch.refinenet{k}{sfx}.resConfUnit{u}.conv{c}.{p}" for u in units for c in (1, 2) for p in wb}
            keys |= {f"scratch.refinenet{k}{sfx}.out_conv.{p}" for p in wb}
    keys |= {f"scratch.output_conv1.{p}" for p in wb}
    keys |= {f"scratch.output_conv2.{i}.{p}" for i in (0, 2) for p in wb}
    keys |= {f"scratch.output_conv1_aux.{k}.{i}.{p}" for k in range(4) for i in range(5) for p in wb}
    keys |= {f"scratch.output_conv2_aux.{k}.{i}.{p}" for k in range(4) for i in (0, 2, 5) for p in wb}
    return keys


def test_dualdpt_state_dict_keys_are_da3s_with_one_shared_aux_layernorm():
    dpt = DualDPT(DIM, FEAT, OUT)
    sd = dpt.state_dict()
    assert set(sd) == _expected_dualdpt_keys()
    ln = dpt.scratch.output_conv2_aux[0][2]
    assert isinstance(ln, torch.nn.LayerNorm)
    assert all(dpt.scratch.output_conv2_aux[k][2] is ln for k in range(4))
    # parameters() de-duplicates the shared module: 4 state_dict entries, one parameter pair
    n_sd = sum(v.numel() for v in sd.values())
    n_params = sum(p.numel() for p in dpt.parameters())
    assert n_sd - n_params == 3 * 2 * 32

    # A DA3 safetensors file holds only output_conv2_aux.0.2.*: strict loading still works and
    # sets the shared LayerNorm (used at level 3).
    other = DualDPT(DIM, FEAT, OUT)
    file_sd = {k: v.clone() for k, v in sd.items() if not any(f"output_conv2_aux.{k2}.2." in k for k2 in (1, 2, 3))}
    file_sd["scratch.output_conv2_aux.0.2.weight"] = torch.linspace(0.5, 1.5, 32)
    other.load_state_dict(file_sd, strict=True)
    torch.testing.assert_close(other.scratch.output_conv2_aux[3][2].weight, torch.linspace(0.5, 1.5, 32))


# ---------------------------------------------------------------------------------- camera decoder


def test_camera_decoder_names_and_outputs():
    dec = CameraDecoder(DIM)
    assert set(dec.state_dict()) == {
        "backbone.0.weight",
        "backbone.0.bias",
        "backbone.2.weight",
        "backbone.2.bias",
        "fc_t.weight",
        "fc_t.bias",
        "fc_qvec.weight",
        "fc_qvec.bias",
        "fc_fov.0.weight",
        "fc_fov.0.bias",
    }
    enc = dec(torch.randn(5, DIM))
    assert enc.shape == (5, 9)
    assert (enc[:, 7:] >= 0).all()  # fov through ReLU


# ---------------------------------------------------------------------------------- GeometryHead


def test_geometry_head_outputs_and_point_map_consistency(head):
    h, w = 3, 4
    feats, cam = _inputs(3, h, w)
    with torch.no_grad():
        out = head(feats, cam)
        enc = head.camera(cam)
    H, W = 14 * h, 14 * w
    shapes = {k: tuple(v.shape) for k, v in out.items()}
    assert shapes == {
        "depth": (3, H, W),
        "depth_conf": (3, H, W),
        "rays": (3, 8 * h, 8 * w, 6),
        "ray_conf": (3, 8 * h, 8 * w),
        "extrinsics": (3, 3, 4),
        "intrinsics": (3, 3, 3),
        "points": (3, H, W, 3),
    }
    assert all(v.dtype == torch.float32 and v.is_contiguous() for v in out.values())
    w2c, K = G.pose_encoding_to_extri_intri(enc, (H, W))
    torch.testing.assert_close(out["extrinsics"], w2c)
    torch.testing.assert_close(out["intrinsics"], K)
    torch.testing.assert_close(out["intrinsics"][:, :2, 2], torch.tensor([W / 2, H / 2]).expand(3, 2))
    # Random weights give extreme cameras (fov near 0 -> f ~ 1e6), so check the wiring exactly here;
    # the unprojection itself is tested in test_geometry.py.
    torch.testing.assert_close(out["points"], G.unproject_depth(out["depth"], K, w2c))


def test_geometry_head_at_a_scale_gives_the_grids_intrinsics_and_their_points(head):
    h, w = 3, 4
    H, W = 14 * h, 14 * w
    size = (H // 2, W // 2)
    feats, cam = _inputs(2, h, w, seed=7)
    with torch.no_grad():
        out = head(feats, cam, out_size=size)
        full = head(feats, cam)
    assert {k: tuple(v.shape[1:]) for k, v in out.items()} == {
        "depth": size,
        "depth_conf": size,
        "rays": (*size, 6),
        "ray_conf": size,
        "extrinsics": (3, 4),
        "intrinsics": (3, 3),
        "points": (*size, 3),
    }
    torch.testing.assert_close(out["extrinsics"], full["extrinsics"])
    K_s = G.intrinsics_of_grid(full["intrinsics"], (H, W), size)
    torch.testing.assert_close(out["intrinsics"], K_s)
    torch.testing.assert_close(out["points"], G.unproject_depth(out["depth"], K_s, out["extrinsics"]))


def test_geometry_head_ray_pose_path_uses_the_ray_cameras_for_points(head):
    feats, cam = _inputs(2, 3, 4, seed=1)
    with torch.no_grad():
        out = head(feats, cam, use_ray_pose=True)
        base = head(feats, cam)
    w2c, K = G.rays_to_extri_intri(out["rays"], out["ray_conf"], (42, 56))
    torch.testing.assert_close(out["extrinsics"], w2c)
    torch.testing.assert_close(out["intrinsics"], K)
    torch.testing.assert_close(out["points"], G.unproject_depth(out["depth"], K, w2c))
    torch.testing.assert_close(out["depth"], base["depth"])
    assert not torch.allclose(out["extrinsics"], base["extrinsics"])


def test_geometry_head_batch_equals_per_frame(head):
    feats, cam = _inputs(3, 2, 3, seed=2)
    with torch.no_grad():
        batch = head(feats, cam)
        single = [head(feats[i : i + 1], cam[i : i + 1]) for i in range(3)]
    for k in batch:
        torch.testing.assert_close(batch[k], torch.cat([s[k] for s in single]), atol=1e-5, rtol=1e-5)


def test_geometry_head_runs_in_fp32_under_autocast(head):
    feats, cam = _inputs(1, 2, 2, seed=3)
    feats, cam = feats.bfloat16(), cam.bfloat16()
    with torch.no_grad():
        ref = head(feats.float(), cam.float())
        with torch.autocast("cpu", dtype=torch.bfloat16):
            out = head(feats, cam)
    for k in ref:
        assert out[k].dtype == torch.float32, k
        torch.testing.assert_close(out[k], ref[k], atol=1e-5, rtol=1e-5)


def test_geometry_head_from_preset():
    from fourrc.model.presets import get_preset

    g = GeometryHead.from_preset(get_preset("tiny"))
    assert g.dpt.norm.normalized_shape == (DIM,)
    assert g.dpt.projects[3].out_channels == 192 and g.dpt.scratch.layer1_rn.out_channels == FEAT


# ---------------------------------------------------------------------------------- DA3 parity

_DA3_REFERENCE = textwrap.dedent(
    r"""
    import sys, torch
    from depth_anything_3.model.dualdpt import DualDPT
    from depth_anything_3.model.cam_dec import CameraDec
    from depth_anything_3.model.utils.transform import pose_encoding_to_extri_intri
    from depth_anything_3.utils.geometry import affine_inverse
    torch.set_num_threads(2)
    out_path = sys.argv[1]
    torch.manual_seed(0)
    dpt = DualDPT(384, features=32, out_channels=(24, 48, 96, 192)).eval()
    dec = CameraDec(dim_in=384).eval()
    g = torch.Generator().manual_seed(1)
    with torch.no_grad():
        for p in list(dpt.parameters()) + list(dec.parameters()):
            if p.ndim == 1:  # LayerNorm affine / biases: random, so that their use is checked
                p.copy_(1.0 + 0.3 * torch.randn(p.shape, generator=g))
    B, S, h, w = 1, 2, 3, 5
    feats = [torch.randn(B, S, h * w, 384, generator=g) for _ in range(4)]
    cam = torch.randn(B, S, 384, generator=g)
    with torch.no_grad():
        o = dpt([(f, cam) for f in feats], 14 * h, 14 * w, patch_start_idx=0)
        enc = dec(cam)
        c2w, K = pose_encoding_to_extri_intri(enc, (14 * h, 14 * w))
        w2c = affine_inverse(torch.cat([c2w, torch.tensor([0, 0, 0, 1.0]).expand(B, S, 1, 4)], -2))[..., :3, :]
    torch.save({
        "dpt": dpt.state_dict(), "dec": dec.state_dict(), "feats": feats, "cam": cam,
        "depth": o["depth"], "depth_conf": o["depth_conf"], "ray": o["ray"], "ray_conf": o["ray_conf"],
        "enc": enc, "w2c": w2c, "K": K,
    }, out_path)
    """
)


@pytest.mark.skipif(not DA3_PYTHON.exists(), reason="DA3 reference venv (.cache/da3-venv) not set up")
def test_geometry_head_matches_da3_reference(tmp_path):
    script = tmp_path / "ref.py"
    script.write_text(_DA3_REFERENCE)
    out = tmp_path / "ref.pt"
    subprocess.run([str(DA3_PYTHON), str(script), str(out)], check=True, capture_output=True, timeout=600)
    ref = torch.load(out)
    head = GeometryHead(DIM, FEAT, OUT).eval()
    # strict: identical key sets (the DA3 module state_dict lists the shared LayerNorm 4 times)
    head.dpt.load_state_dict(ref["dpt"], strict=True)
    head.camera.load_state_dict(ref["dec"], strict=True)
    B, S = ref["cam"].shape[:2]
    tokens = torch.stack([f.reshape(B * S, 3, 5, DIM) for f in ref["feats"]], dim=1)
    with torch.no_grad():
        out = head(tokens, ref["cam"].reshape(B * S, DIM))
    torch.testing.assert_close(out["depth"], ref["depth"].reshape(B * S, 42, 70), atol=0, rtol=1e-5)
    torch.testing.assert_close(out["depth_conf"], ref["depth_conf"].reshape(B * S, 42, 70), atol=0, rtol=1e-5)
    torch.testing.assert_close(out["rays"], ref["ray"].reshape(B * S, 24, 40, 6), atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(out["ray_conf"], ref["ray_conf"].reshape(B * S, 24, 40), atol=0, rtol=1e-5)
    torch.testing.assert_close(out["extrinsics"], ref["w2c"].reshape(B * S, 3, 4), atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(out["intrinsics"], ref["K"].reshape(B * S, 3, 3), atol=1e-5, rtol=1e-6)
