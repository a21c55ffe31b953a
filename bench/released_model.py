"""The released 4RC design on this machine: encode time, peak memory, latent bytes, head latency.

    .venv/bin/python bench/released_model.py --preset 4rc-giant --frames 8 --resolution 512
    .venv/bin/python bench/released_model.py --checkpoint DIR          # e.g. the downloaded Luo-Yihang/4RC

Without ``--checkpoint`` the preset is built with seeded random weights (the architecture, not the
values, sets the cost).  One run measures, in this order:

1. the encoder over ``--frames`` frames of a 4:3 video at ``--resolution`` (the released
   pre-processing: 512 px gives 378 x 504, 27 x 36 patches), ``--device`` (bf16 autocast on CUDA,
   as the server), after one warm-up on 2 frames; wall time and the process's peak RSS
   (``ru_maxrss``; on CUDA also ``torch.cuda.max_memory_allocated``);
2. the bytes of one frame's latent record as cached (fp16, ``FrameLatent.to_bytes``);
3. the ONNX export of the heads (cached under ``--cache`` by checkpoint hash) and the median of
   ``--repeats`` ONNX Runtime calls per head at batch 1 on that frame's latents: geometry (depth,
   rays, camera, points of one frame), camera, motion (ΔP of one source frame to one target time).
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]


def build(args):
    from fourrc.model import FourRC, ModelConfig, load_checkpoint
    from fourrc.model.checkpoint import CheckpointInfo, missing_parts, state_hash

    if args.checkpoint:
        return load_checkpoint(args.checkpoint)
    torch.manual_seed(0)
    config = ModelConfig(preset=args.preset)
    model = FourRC(config).eval()
    info = CheckpointInfo(
        hash=state_hash(model, config),
        format="random",
        preset=args.preset,
        config=config,
        missing_parts=missing_parts(config),
        trained=False,
    )
    model.checkpoint_hash = info.hash
    return model, info


def peak_rss_gib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2  # KiB on Linux


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="4rc-giant")
    ap.add_argument("--checkpoint", help="a checkpoint instead of seeded random weights")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--threads", type=int, default=0, help="torch and ORT threads (0: all cores)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cache", type=Path, default=ROOT / ".cache" / "bench-released")
    ap.add_argument("--skip-heads", action="store_true", help="encode only (no ONNX export)")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)

    from fourrc.model.preprocess import normalize, processed_size, spec_for

    t0 = time.perf_counter()
    model, info = build(args)
    model = model.to(args.device)
    spec = spec_for(model.config)
    H, W = processed_size(3 * 1000, 4 * 1000, args.resolution, spec.resize)  # a 4:3 source frame
    load_s = time.perf_counter() - t0
    params = sum(p.numel() for p in model.parameters())
    rng = np.random.default_rng(0)
    frames = rng.integers(0, 256, (args.frames, H, W, 3), dtype=np.uint8)
    x = torch.from_numpy(normalize(frames, spec.normalization)).to(args.device)
    ts = torch.arange(args.frames, dtype=torch.float64) / 30
    amp = torch.bfloat16 if args.device.startswith("cuda") else None
    model.encode(x[:2], ts[:2], autocast_dtype=amp)  # warm-up
    if args.device.startswith("cuda"):
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
    t0 = time.perf_counter()
    latent = model.encode(x, ts, autocast_dtype=amp)
    if args.device.startswith("cuda"):
        torch.cuda.synchronize()
    encode_s = time.perf_counter() - t0
    records = latent.split()
    frame_bytes = len(records[0].to_bytes("float16"))
    result = {
        "preset": info.preset,
        "format": info.format,
        "params_M": round(params / 1e6, 1),
        "device": args.device,
        "threads": torch.get_num_threads(),
        "frames": args.frames,
        "image_size": [H, W],
        "patch_grid": [H // 14, W // 14],
        "load_s": round(load_s, 1),
        "encode_s": round(encode_s, 2),
        "encode_s_per_frame": round(encode_s / args.frames, 2),
        "peak_rss_GiB": round(peak_rss_gib(), 2),
        "latent_bytes_per_frame": frame_bytes,
        "latent_MiB_per_frame": round(frame_bytes / 2**20, 2),
    }
    if args.device.startswith("cuda"):
        result["cuda_peak_GiB"] = round(torch.cuda.max_memory_allocated() / 2**30, 2)
    print(json.dumps(result), flush=True)

    if not args.skip_heads:
        from fourrc.export import ensure_export, load_heads

        model = model.to("cpu")
        t0 = time.perf_counter()
        export_dir = ensure_export(model, info, args.cache)
        result["export_s"] = round(time.perf_counter() - t0, 1)
        heads = load_heads(export_dir, checkpoint_hash=info.hash, threads=args.threads)
        f0, f1 = records[0], records[1]
        pt = lambda f: f.patch_tokens[None].astype(np.float32)  # noqa: E731
        calls = {
            "geometry": lambda: heads.geometry.run({"patch_tokens": pt(f0), "camera_token": f0.camera_token[None]}),
            "camera": lambda: heads.camera.run({"camera_token": f0.camera_token[None], "image_size": np.array([H, W])}),
            "motion": lambda: heads.motion.run(
                {"source_tokens": pt(f0), "target_tokens": pt(f1), "target_time_token": f1.time_token[None]}
            ),
        }
        for name, call in calls.items():
            call()  # warm-up
            times = []
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                call()
                times.append(time.perf_counter() - t0)
            result[f"ort_{name}_ms"] = round(statistics.median(times) * 1e3, 1)
        result["peak_rss_GiB"] = round(peak_rss_gib(), 2)
        print(json.dumps(result), flush=True)
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
