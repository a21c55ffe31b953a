"""Per-call cost of the heads against this machine's limit: eager PyTorch vs ORT fp32 vs ORT int8,
FLOPs, GFLOP/s and the fraction of the measured peak, per head and per stage / operator family.

    .venv/bin/python bench/heads.py                       # tiny + small, 252 long side, 4:3, 1 and 2 threads
    .venv/bin/python bench/heads.py --presets small --resolution 504 --threads 4

For each preset a model with seeded random head weights is exported once (fp32, and the int8
heads of ``fourrc heads --int8``; cached under ``.cache/bench-heads/``, keyed by the weights'
hash).  Each head is called with batch 1 on the model's own latents of a synthetic scene (stored
through fp16, as served) at the patch grid of a 4:3 frame at the given long side.

Timing: eager, ORT fp32 and ORT int8 calls are interleaved (e, f, i, e, f, i, ...) after warm-up so
that load changes on a shared machine hit all three alike; figures are medians and the ratios
are what to read.  Every engine gets the same number of intra-op threads.  The machine's peak is
this process's sustained ORT fp32 MatMul and Conv GFLOP/s (``bench/roofline.py``), measured
before and after each thread count's heads (the larger is kept: a busy neighbour only lowers it).

FLOPs are counted from each exported graph at the run's shapes (MatMul, Gemm, Conv,
ConvTranspose; 2 per multiply-add); the second table splits each head's ORT kernel time by
stage and operator family from ORT's profiler.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]


def _roofline():
    spec = importlib.util.spec_from_file_location("roofline", ROOT / "bench" / "roofline.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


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


def bench_interleaved(fns: list, warmup: int, repeats: int) -> list[float]:
    """Median ms of each callable, called in turn (a, b, c, a, b, c, ...)."""
    for _ in range(warmup):
        for fn in fns:
            fn()
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(repeats):
        for t, fn in zip(times, fns):
            t.append(timed(fn))
    return [statistics.median(t) for t in times]


def head_feeds(model, frames) -> dict:
    """Per head, (ORT feeds, eager callable) on the latents of two frames."""
    from fourrc.model.geometry import pose_encoding_to_extri_intri

    a, b = frames[0], frames[1]
    tok = a.patch_tokens[None].astype(np.float32)
    tgt = b.patch_tokens[None].astype(np.float32)
    cam = a.camera_token[None].astype(np.float32)
    tt = b.time_token[None].astype(np.float32)
    H, W = a.image_size
    T = {k: torch.from_numpy(v) for k, v in dict(tok=tok, tgt=tgt, cam=cam, tt=tt).items()}
    return {
        "geometry": (
            {"patch_tokens": tok, "camera_token": cam},
            lambda: model.geometry_head(T["tok"], T["cam"]),
        ),
        "camera": (
            {"camera_token": cam, "image_size": np.array([H, W], np.int64)},
            lambda: pose_encoding_to_extri_intri(model.geometry_head.camera(T["cam"]), (H, W)),
        ),
        "motion": (
            {"source_tokens": tok, "target_tokens": tgt, "target_time_token": tt},
            lambda: model.motion_head(T["tok"], T["tgt"], T["tt"]),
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
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--warmup", type=int, default=2)
    ap.add_argument("--profile-runs", type=int, default=5)
    ap.add_argument("--cache", type=Path, default=ROOT / ".cache" / "bench-heads")
    args = ap.parse_args(argv)

    from fourrc.export import ensure_export, load_heads
    from fourrc.export.quantize import CHECK_SEED, scene_latents

    rl = _roofline()
    print(
        f"# heads, batch 1, 4:3 frame at long side {args.resolution}, the model's own latents of synthetic "
        f"scene {CHECK_SEED} (fp16-stored); median of {args.repeats} interleaved calls after {args.warmup} "
        f"warm-up; torch {torch.__version__}, onnxruntime {__import__('onnxruntime').__version__}"
    )
    head_rows, stage_rows, peaks = [], [], []
    for preset in args.presets:
        model, info = build(preset)
        t0 = time.perf_counter()
        fp32_dir = ensure_export(model, info, args.cache)
        int8_dir = ensure_export(model, info, args.cache, int8=True)
        print(f"# {preset}: exports ready in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
        torch.set_num_threads(1)
        frames = scene_latents(model, CHECK_SEED, frames=2, resolution=args.resolution)
        h, w = frames[0].patch_grid
        cases = head_feeds(model, frames)
        flops = {}
        for name, (feeds, _) in cases.items():
            path = fp32_dir / f"{name}.onnx"
            flops[name] = rl.count_flops(
                path, {k: v.shape for k, v in feeds.items()}, feeds, split_stages=name == "motion"
            )
        for threads in args.threads:
            torch.set_num_threads(threads)
            peak0 = rl.machine_peak(threads)
            fp32 = load_heads(fp32_dir, checkpoint_hash=info.hash, threads=threads)
            int8 = load_heads(int8_dir, checkpoint_hash=info.hash, threads=threads)
            ms = {}
            with torch.inference_mode():
                for name, (feeds, eager) in cases.items():
                    f_sess, i_sess = fp32.sessions()[name], int8.sessions()[name]
                    ms[name] = bench_interleaved(
                        [eager, lambda s=f_sess, f=feeds: s.run(f), lambda s=i_sess, f=feeds: s.run(f)],
                        args.warmup,
                        args.repeats,
                    )
            peak1 = rl.machine_peak(threads)
            peak = {k: max(peak0[k], peak1[k]) for k in ("MatMul", "Conv", "peak")}
            peaks.append((preset, threads, peak))
            for name, (te, tf, ti) in ms.items():
                g = flops[name]["total"] / 1e9
                head_rows.append((preset, threads, name, f"{w}x{h}", g, te, tf, ti, peak["peak"]))
                for precision, d in (("fp32", fp32_dir), ("int8", int8_dir)):
                    if name == "camera":
                        continue
                    prof = rl.profile_families(
                        d / f"{name}.onnx", cases[name][0], threads, args.profile_runs, split_stages=name == "motion"
                    )
                    for stage, fams in prof["by_stage"].items():
                        for fam, t in sorted(fams.items(), key=lambda kv: -kv[1]):
                            gf = flops[name]["by_stage_family"].get(stage, {}).get(fam, 0) / 1e9
                            stage_rows.append(
                                (preset, threads, name, precision, stage, fam, gf, t, peak.get(fam, peak["peak"]))
                            )
                    stage_rows.append(
                        (preset, threads, name, precision, "all", "kernels", None, prof["kernel_ms"], None)
                    )
                    if precision == "fp32":
                        top = ", ".join(f"{op} {t:.1f}" for op, t in list(prof["by_op"].items())[:8])
                        print(f"# {preset} {threads} thr {name} fp32 top ops (ms): {top}", file=sys.stderr)
            del fp32, int8
            print(f"# {preset} {threads} thr done", file=sys.stderr, flush=True)

    print("\n## machine peak (sustained ORT fp32, this run)\n")
    print("| preset run | threads | MatMul GFLOP/s | Conv GFLOP/s |")
    print("|---|---:|---:|---:|")
    for preset, threads, p in peaks:
        print(f"| {preset} | {threads} | {p['MatMul']:.1f} | {p['Conv']:.1f} |")
    print("\n## per head\n")
    print(
        "| preset | thr | head | grid | GFLOP | eager ms | ORT fp32 ms | ORT int8 ms | eager/fp32 | fp32/int8 "
        "| eager GFLOP/s | fp32 GFLOP/s | int8 GOP/s | eager % peak | fp32 % peak |"
    )
    print("|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for preset, threads, name, grid, g, te, tf, ti, pk in head_rows:
        print(
            f"| {preset} | {threads} | {name} | {grid} | {g:.3g} | {te:.2f} | {tf:.2f} | {ti:.2f} | {te / tf:.2f}x "
            f"| {tf / ti:.2f}x | {g / te * 1e3:.1f} | {g / tf * 1e3:.1f} | {g / ti * 1e3:.1f} "
            f"| {100 * g / te * 1e3 / pk:.0f} % | {100 * g / tf * 1e3 / pk:.0f} % |"
        )
    print("\n## per stage and operator family (ORT profiler, kernel time per call)\n")
    print("| preset | thr | head | precision | stage | family | GFLOP | ms | GFLOP/s | % of family peak |")
    print("|---|---:|---|---|---|---|---:|---:|---:|---:|")
    for preset, threads, name, precision, stage, fam, gf, t, pk in stage_rows:
        if gf is None:
            print(f"| {preset} | {threads} | {name} | {precision} | all | all kernels | | {t:.2f} | | |")
            continue
        rate = gf / t * 1e3 if gf and t else 0.0
        pct = f"{100 * rate / pk:.0f} %" if gf and precision == "fp32" else ""
        print(
            f"| {preset} | {threads} | {name} | {precision} | {stage} | {fam} | {gf:.3g} | {t:.2f} "
            f"| {rate:.1f} | {pct} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
