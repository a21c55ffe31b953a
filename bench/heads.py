"""Per-call latency of the heads: PyTorch eager vs ONNX Runtime, side by side, from one run.

    .venv/bin/python bench/heads.py                       # tiny + small, 252 long side, 4:3
    .venv/bin/python bench/heads.py --presets small --resolution 504 --threads 4

For each preset a model with seeded random weights is exported once (cached under
``.cache/bench-heads/``, keyed by the weights' hash) and each head is called with batch 1 on
random latents of the patch grid of a 4:3 frame at the given long side.  Eager and ORT calls are
interleaved (eager, ORT, eager, ORT, ...) after warm-up so that load changes on a shared machine
hit both alike; the figures are medians.  Both use the same number of intra-op threads; each thread count is measured separately (on a
small shared VM, torch's OpenMP pool with 2 threads can be many times slower than with 1 when the
other core is busy, while ORT's own pool degrades gracefully: compare the 1-thread rows).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]


def build(preset: str, seed: int = 0):
    from fourrc.model import CheckpointInfo, FourRC, ModelConfig
    from fourrc.model.checkpoint import missing_parts, state_hash

    torch.manual_seed(seed)
    config = ModelConfig(preset=preset)
    model = FourRC(config).eval()
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():  # non-zero adaLN gates, realistic FoV (as the tests)
        for head in (model.geometry_head, model.motion_head):
            for p in head.parameters():
                p.add_(torch.randn(p.shape, generator=gen) * 0.05)
        model.geometry_head.camera.fc_fov[0].bias.fill_(1.2)
    info = CheckpointInfo(
        hash=state_hash(model, config),
        format="random",
        preset=preset,
        config=config,
        missing_parts=missing_parts(config),
        trained=False,
    )
    return model, info


def timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return (time.perf_counter() - t0) * 1e3


def bench_pair(eager, ort_run, warmup: int, repeats: int) -> tuple[float, float]:
    for _ in range(warmup):
        eager()
        ort_run()
    te, to = [], []
    for _ in range(repeats):
        te.append(timed(eager))
        to.append(timed(ort_run))
    return statistics.median(te), statistics.median(to)


def head_cases(model, heads, T: dict, image_hw: tuple[int, int]) -> dict:
    """Per head, the (eager, ORT) pair of callables on the same inputs."""
    from fourrc.model.geometry import pose_encoding_to_extri_intri

    tok, tgt, cam, tt = (T[k].numpy() for k in ("tok", "tgt", "cam", "tt"))
    H, W = image_hw
    return {
        "geometry": (
            lambda: model.geometry_head(T["tok"], T["cam"]),
            lambda: heads.geometry.run({"patch_tokens": tok, "camera_token": cam}),
        ),
        "camera": (
            lambda: pose_encoding_to_extri_intri(model.geometry_head.camera(T["cam"]), (H, W)),
            lambda: heads.camera.run({"camera_token": cam, "image_size": np.array([H, W], np.int64)}),
        ),
        "motion": (
            lambda: model.motion_head(T["tok"], T["tgt"], T["tt"]),
            lambda: heads.motion.run({"source_tokens": tok, "target_tokens": tgt, "target_time_token": tt}),
        ),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--presets", nargs="+", default=["tiny", "small"])
    ap.add_argument("--resolution", type=int, default=252, help="long side of the processed frame (4:3 landscape)")
    ap.add_argument(
        "--threads",
        type=int,
        nargs="+",
        default=[1, 2],
        help="intra-op thread counts to measure (torch and ORT get the same)",
    )
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--cache", type=Path, default=ROOT / ".cache" / "bench-heads")
    args = ap.parse_args(argv)

    from fourrc.export import ensure_export, load_heads
    from fourrc.model.preprocess import processed_size

    H, W = processed_size(3 * args.resolution, 4 * args.resolution, args.resolution)  # a 4:3 frame
    h, w = H // 14, W // 14
    print(
        f"# heads latency, batch 1, processed frame {W}x{H} (4:3 at long side {args.resolution}) = "
        f"{w}x{h} patches, median of {args.repeats} interleaved calls "
        f"after {args.warmup} warm-up; torch {torch.__version__}"
    )
    for preset in args.presets:
        model, info = build(preset)
        t0 = time.perf_counter()
        export_dir = ensure_export(model, info, args.cache)
        print(f"# {preset}: export ready in {time.perf_counter() - t0:.0f} s ({export_dir.name[:12]})", file=sys.stderr)
        C2 = model.preset.feature_dim
        rng = np.random.default_rng(0)
        tok = rng.standard_normal((1, 4, h, w, C2)).astype(np.float32)
        tgt = rng.standard_normal((1, 4, h, w, C2)).astype(np.float32)
        cam = rng.standard_normal((1, C2)).astype(np.float32)
        tt = rng.standard_normal((1, 4, C2)).astype(np.float32)
        T = {k: torch.from_numpy(v) for k, v in dict(tok=tok, tgt=tgt, cam=cam, tt=tt).items()}
        for threads in args.threads:
            torch.set_num_threads(threads)
            heads = load_heads(export_dir, checkpoint_hash=info.hash, threads=threads)
            cases = head_cases(model, heads, T, (H, W))
            with torch.inference_mode():
                for name, (eager, ort_run) in cases.items():
                    te, to = bench_pair(eager, ort_run, args.warmup, args.repeats)
                    print(
                        f"{preset:6s} {threads} thr  {name:9s} eager {te:9.2f} ms   ORT {to:9.2f} ms   "
                        f"eager/ORT {te / to:6.2f}x",
                        flush=True,
                    )
            del heads
    return 0


if __name__ == "__main__":
    sys.exit(main())
