"""Does batching pay on this CPU?  Per-item ms of each head by batch size, interleaved.

    .venv/bin/python bench/batching.py                        # default model, 112 and 252 px, 1 and 2 threads
    .venv/bin/python bench/batching.py --resolutions 252 --batches 1 2 4 8 16 --precision int8

The default model (the shipped checkpoint) is exported once into ``.cache/bench-heads/`` and fed
its own latents of a synthetic scene (stored through fp16, as served).  For each head, resolution
and thread count, one call per batch size is made in turn (b1, b2, b4, b8, b1, b2, ...), so that a
neighbour's load hits every batch size alike; the figures are medians of per-item ms (call ms /
batch) and the gain over batch 1 (> 1: batching pays).  This is what the server's head batcher
(``FOURRC_BATCH_MAX_SIZE``, ``FOURRC_BATCH_MAX_WAIT_MS``) can win at best: a merged call of b
requests against b single calls.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def stack(feeds: list[dict[str, np.ndarray]], b: int) -> dict[str, np.ndarray]:
    """A batch of b items, cycling through ``feeds`` (batch-1 each)."""
    return {k: np.concatenate([feeds[i % len(feeds)][k] for i in range(b)]) for k in feeds[0]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolutions", type=int, nargs="+", default=[112, 252])
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--heads", nargs="+", default=["geometry", "motion"])
    ap.add_argument("--precision", choices=("fp32", "int8"), default="fp32")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--cache", type=Path, default=ROOT / ".cache" / "bench-heads")
    args = ap.parse_args(argv)

    import torch

    from fourrc.export import ensure_export, load_heads
    from fourrc.export.quantize import CHECK_SEED, head_feeds, scene_latents
    from fourrc.model.default import load_default_model

    torch.set_num_threads(1)
    model, info = load_default_model()
    export_dir = ensure_export(model, info, args.cache, int8=args.precision == "int8")
    print(
        f"# per-item ms by batch size, default model {info.preset} ({info.hash[:12]}), ORT {args.precision}, "
        f"the model's own latents of synthetic scene {CHECK_SEED}; median of {args.repeats} interleaved rounds"
    )
    print("\n| head | frame | thr | batch | ms / call | ms / item | gain vs batch 1 |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for res in args.resolutions:
        frames = scene_latents(model, CHECK_SEED, frames=max(args.batches) // 2 + 2, resolution=res)
        H, W = frames[0].image_size
        feeds = head_feeds(frames)
        for threads in args.threads:
            heads = load_heads(export_dir, checkpoint_hash=info.hash, threads=threads)
            for name in args.heads:
                sess = heads.sessions()[name]
                batches = {b: stack(feeds[name], b) for b in args.batches}
                for b in args.batches:  # warm-up: each shape allocates once
                    sess.run(batches[b])
                times: dict[int, list[float]] = {b: [] for b in args.batches}
                for _ in range(args.repeats):
                    for b in args.batches:
                        t0 = time.perf_counter()
                        sess.run(batches[b])
                        times[b].append((time.perf_counter() - t0) * 1e3)
                single = statistics.median(times[args.batches[0]]) / args.batches[0]
                for b in args.batches:
                    call = statistics.median(times[b])
                    print(
                        f"| {name} | {W}x{H} | {threads} | {b} | {call:.1f} | {call / b:.1f} | {single / (call / b):.2f}x |",
                        flush=True,
                    )
            del heads
    return 0


if __name__ == "__main__":
    sys.exit(main())
