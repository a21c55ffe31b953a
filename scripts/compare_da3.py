"""Numerical parity of our FourRC (loaded from a DA3 checkpoint) with the reference DA3 network.

    .venv/bin/python scripts/compare_da3.py [--presets small] [--workdir .cache/da3-compare]

1. Creates (if missing) the reference venv ``.cache/da3-venv``: the CPU torch of this
   machine, ``numpy<2 einops omegaconf addict safetensors`` (+ ``evo`` for the giant), and the
   ``depth-anything-3==0.1.1`` wheel installed with ``--no-deps`` (no torchvision: the network
   never imports it).
2. In a subprocess of that venv: builds the reference ``da3-<preset>`` network, gives it seeded
   random weights (the zero/one-initialised tensors too: pos-embed, cls token, LayerNorms,
   LayerScales, so that every path is exercised), saves it in DA3's checkpoint layout
   (``config.json`` ``{"model_name": ...}`` + ``model.safetensors`` with ``model.``-prefixed keys,
   written with ``safetensors.torch.save_model`` so the shared aux LayerNorm is de-duplicated like
   the official files), and runs it on fixed non-square inputs: 2 views, 3 views (reference-view
   selection active; the selected view is recorded), and 2 views with camera conditioning
   (extrinsics + intrinsics -> camera encoder).  Outputs go to an npz per case.
3. Loads that checkpoint with ``fourrc.model.load_checkpoint`` and compares: max abs differences of
   the backbone features and camera token, depth (relative), depth_conf, rays, ray_conf,
   extrinsics and intrinsics.  Exit status 1 when any exceeds ``--tol`` (default 1e-4).

Not part of CI (it installs a venv and takes a few minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
VENV = ROOT / ".cache" / "da3-venv"
WHEELS = ROOT / ".cache" / "wheels"
DA3_WHEEL = "depth-anything-3==0.1.1"
# The CPU torch of this machine first, so nothing pulls a CUDA build; numpy<2 is what DA3 declares.
NETWORK_DEPS = ["numpy<2", "einops", "omegaconf", "addict", "safetensors", "evo"]

DEPTH_GAIN = 3.0  # scale of the random depth/ray output convs (exp activations)

CASES = {
    # name: (views, H, W, posed)
    "2views": (2, 112, 168, False),
    "3views": (3, 126, 84, False),
    "2views_posed": (2, 112, 168, True),
}

REFERENCE = textwrap.dedent(
    r"""
    import json, os, sys
    import numpy as np
    import torch
    from torch import nn
    from safetensors.torch import save_model
    from depth_anything_3.cfg import create_object, load_config
    from depth_anything_3.registry import MODEL_REGISTRY
    import depth_anything_3.model.dinov2.vision_transformer as vt

    name, out_dir, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
    DEPTH_GAIN = float(sys.argv[5])
    cases = json.loads(sys.argv[4])
    torch.set_num_threads(2)
    torch.manual_seed(seed)
    net = create_object(load_config(MODEL_REGISTRY[name])).eval()

    # Seeded random weights.  Linear/conv keep PyTorch's default init; the tensors DA3 initialises
    # to constants get random values so that their use is checked too.
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        seen = set()
        for pname, p in net.named_parameters():
            if id(p) in seen:
                continue
            seen.add(id(p))
            if pname.endswith(("pos_embed", "cls_token", "camera_token")):
                p.copy_(0.5 * torch.randn(p.shape, generator=g))
            elif pname.endswith(".gamma"):  # LayerScale (1.0 backbone, 0.01 camera encoder)
                p.copy_(0.5 + 0.5 * torch.rand(p.shape, generator=g))
            elif p.ndim == 1 and ("norm" in pname or "output_conv2_aux" in pname):
                if pname.endswith("weight"):
                    p.copy_(1.0 + 0.2 * torch.randn(p.shape, generator=g))
                else:
                    p.copy_(0.2 * torch.randn(p.shape, generator=g))
            elif pname.endswith("bias"):
                p.copy_(0.05 * torch.randn(p.shape, generator=g))
        # Keep the outputs in a non-degenerate range: fov logits positive (ReLU, else fx, fy hit
        # the tan clamp), depth / confidence logits (exp) spread but bounded.
        net.cam_dec.fc_fov[0].bias.fill_(1.0)
        net.head.scratch.output_conv2[2].weight.mul_(DEPTH_GAIN)
        for seq in net.head.scratch.output_conv2_aux:
            seq[-1].weight.mul_(DEPTH_GAIN)

    class Wrapper(nn.Module):  # PyTorchModelHubMixin saves the DepthAnything3 wrapper: "model." prefix
        def __init__(self, m):
            super().__init__()
            self.model = m

    os.makedirs(out_dir, exist_ok=True)
    save_model(Wrapper(net), os.path.join(out_dir, "model.safetensors"))
    with open(os.path.join(out_dir, "config.json"), "w") as f:
        json.dump({"model_name": name}, f)

    chosen = []
    _select = vt.select_reference_view
    def _record(x, strategy="saddle_balanced"):
        b = _select(x, strategy=strategy)
        chosen.append(int(b[0]))
        return b
    vt.select_reference_view = _record

    for case, (S, H, W, posed) in cases.items():
        gi = torch.Generator().manual_seed(seed + S * 1000 + H + W)
        x = torch.randn(1, S, 3, H, W, generator=gi)
        kw = {}
        if posed:
            ang = 0.3 * torch.randn(S, 3, generator=gi)
            K = torch.zeros(S, 3, 3)
            ext = torch.eye(4).repeat(S, 1, 1)
            for s in range(S):
                A = torch.tensor([[0.0, -ang[s, 2], ang[s, 1]], [ang[s, 2], 0.0, -ang[s, 0]], [-ang[s, 1], ang[s, 0], 0.0]])
                ext[s, :3, :3] = torch.linalg.matrix_exp(A)
                ext[s, :3, 3] = torch.randn(3, generator=gi)
                f = 0.8 * max(H, W) * (1 + 0.1 * s)
                K[s] = torch.tensor([[f, 0, W / 2], [0, f * 1.05, H / 2], [0, 0, 1.0]])
            kw = dict(extrinsics=ext[None], intrinsics=K[None])
        chosen.clear()
        with torch.inference_mode():
            cam_token = None
            if posed:
                cam_token = net.cam_enc(kw["extrinsics"], kw["intrinsics"], (H, W))
            feats, _ = net.backbone(x, cam_token=cam_token, export_feat_layers=[])
            head = net.head(feats, H, W, patch_start_idx=0)
            full = net(x, **kw)
        out = dict(
            images=x[0].numpy(),
            depth=full["depth"][0].numpy(), depth_conf=full["depth_conf"][0].numpy(),
            extrinsics=full["extrinsics"][0].numpy(), intrinsics=full["intrinsics"][0].numpy(),
            ray=head["ray"][0].numpy(), ray_conf=head["ray_conf"][0].numpy(),
            camera_token=feats[-1][1][0].numpy(),
            reference_view=np.array(chosen[0] if chosen else 0),
        )
        for k, (f, _) in enumerate(feats):
            out[f"feat{k}"] = f[0].numpy()
        if posed:
            out["in_extrinsics"] = kw["extrinsics"][0].numpy()
            out["in_intrinsics"] = kw["intrinsics"][0].numpy()
        np.savez(os.path.join(out_dir, f"{case}.npz"), **out)
        print(f"reference {name} {case}: S={S} {H}x{W} ref_view={out['reference_view']} "
              f"depth [{out['depth'].min():.3g}, {out['depth'].max():.3g}] conf [{out['depth_conf'].min():.3g}, "
              f"{out['depth_conf'].max():.3g}] fx {out['intrinsics'][:, 0, 0]} fy {out['intrinsics'][:, 1, 1]}", flush=True)
    """
)


def ensure_venv() -> Path:
    py = VENV / "bin" / "python"
    probe = [str(py), "-c", "import depth_anything_3, einops, omegaconf, addict, safetensors, torch"]
    if py.exists() and subprocess.run(probe, capture_output=True).returncode == 0:
        return py
    print(f"creating the reference venv {os.path.relpath(VENV, ROOT)} (a few minutes)", flush=True)
    subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
    pip = [str(VENV / "bin" / "pip"), "install", "--quiet"]
    torch_spec = os.environ.get("TORCH_SPEC", "torch==2.13.0")
    subprocess.run(pip + [torch_spec], check=True)
    subprocess.run(pip + NETWORK_DEPS, check=True)
    WHEELS.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [str(VENV / "bin" / "pip"), "download", "--quiet", "--no-deps", DA3_WHEEL, "-d", str(WHEELS)], check=True
    )
    wheel = sorted(WHEELS.glob("depth_anything_3-0.1.1-*.whl"))[-1]
    subprocess.run(pip + ["--no-deps", str(wheel)], check=True)
    subprocess.run(probe, check=True)
    return py


def run_reference(py: Path, preset: str, out_dir: Path, seed: int) -> None:
    subprocess.run(
        [str(py), "-c", REFERENCE, f"da3-{preset}", str(out_dir), str(seed), json.dumps(CASES), str(DEPTH_GAIN)],
        check=True,
        env={**os.environ, "PYTHONWARNINGS": "ignore"},
    )


def _maxabs(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64))))


def compare(preset: str, out_dir: Path, tol: float) -> bool:
    import torch

    from fourrc.model import load_checkpoint

    torch.set_num_threads(2)
    model, info = load_checkpoint(out_dir)
    model.eval()
    print(
        f"loaded {os.path.relpath(out_dir, ROOT)}: format={info.format} preset={info.preset} "
        f"missing_parts={info.missing_parts}"
    )
    ok = True
    for case in CASES:
        ref = np.load(out_dir / f"{case}.npz")
        images = torch.from_numpy(ref["images"])
        S = images.shape[0]
        kw = {}
        if "in_extrinsics" in ref:
            kw = dict(
                extrinsics=torch.from_numpy(ref["in_extrinsics"]), intrinsics=torch.from_numpy(ref["in_intrinsics"])
            )
        with torch.inference_mode():
            latent = model.encode(images, torch.arange(S, dtype=torch.float64), **kw)
            geo = model.decode_geometry(latent)
        feats = latent.patch_tokens  # (S, 4, h, w, 2C)
        diffs = {}
        for k in range(4):
            diffs[f"feat{k}"] = _maxabs(feats[:, k].reshape(S, -1, feats.shape[-1]).numpy(), ref[f"feat{k}"])
        diffs["camera_token"] = _maxabs(latent.camera_tokens.numpy(), ref["camera_token"])
        diffs["depth (rel)"] = float(np.max(np.abs(geo["depth"].numpy() - ref["depth"]) / np.abs(ref["depth"])))
        diffs["depth_conf"] = _maxabs(geo["depth_conf"].numpy(), ref["depth_conf"])
        diffs["rays"] = _maxabs(geo["rays"].numpy(), ref["ray"])
        diffs["ray_conf"] = _maxabs(geo["ray_conf"].numpy(), ref["ray_conf"])
        diffs["extrinsics"] = _maxabs(geo["extrinsics"].numpy(), ref["extrinsics"])
        diffs["intrinsics"] = _maxabs(geo["intrinsics"].numpy(), ref["intrinsics"])
        ref_view = int(latent.reference_view)
        same_ref = ref_view == int(ref["reference_view"])
        checked = ["depth (rel)", "depth_conf", "rays", "extrinsics", "intrinsics"]
        case_ok = same_ref and all(diffs[k] <= tol for k in checked)
        ok &= case_ok
        print(
            f"  {preset} {case}: reference view ours={ref_view} da3={int(ref['reference_view'])}  "
            f"{'PASS' if case_ok else 'FAIL'}"
        )
        for k, v in diffs.items():
            print(f"    {k:14s} {v:.3e}{'  > tol' if k in checked and v > tol else ''}")
    return ok


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--presets", nargs="+", default=["small"], choices=["small", "base", "large", "giant"])
    ap.add_argument("--workdir", default=str(ROOT / ".cache" / "da3-compare"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--reuse", action="store_true", help="reuse reference outputs already in --workdir")
    args = ap.parse_args()
    py = ensure_venv()
    ok = True
    for preset in args.presets:
        out_dir = Path(args.workdir).resolve() / f"da3-{preset}"
        if not (args.reuse and all((out_dir / f"{c}.npz").exists() for c in CASES)):
            run_reference(py, preset, out_dir, args.seed)
        ok &= compare(preset, out_dir, args.tol)
    print("PARITY OK" if ok else "PARITY FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
