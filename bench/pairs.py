"""A many-pair POST /query end to end at several motion pixel budgets, side by side.

    .venv/bin/python bench/pairs.py                       # default model, 252 px, 8 frames, 1 and 2 threads
    .venv/bin/python bench/pairs.py --resolution 112 --budgets 100000 100000000

One server per (budget, threads) (uvicorn, embedded store and worker, ``FOURRC_ORT_THREADS`` =
``FOURRC_TORCH_THREADS`` = threads, ``FOURRC_BATCH_MOTION_PIXELS_PER_THREAD`` = budget), the same
synthetic video uploaded to each; then one POST /query of source 0 to every other frame
(fields=motion) per server in turn, ``--repeats`` rounds, so a neighbour's load hits every budget
alike.  Prints the client p50 and the motion head's p50 (``Server-Timing``) per budget, and each
budget's speed-up over the first.  A budget of 1e8 pixels a thread is the batcher without one (all
pairs, up to ``FOURRC_BATCH_MAX_SIZE``, in one call).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "bench"))

from query_vs_encode import Server, upload_and_wait  # noqa: E402
from support import write_synthetic_video  # noqa: E402

from fourrc.model.heads.dpt import PATCH_SIZE  # noqa: E402
from fourrc.server.heads.batcher import pixel_budget  # noqa: E402
from fourrc.server.settings import Settings  # noqa: E402
from fourrc.server.timing import parse as parse_server_timing  # noqa: E402


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--resolution", type=int, default=252, help="long side, at most 256 (the video's)")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--budgets", type=int, nargs="+", default=[100_000_000, 100_000])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--onnx-cache", type=Path, default=ROOT / ".cache" / "bench-onnx")
    a = ap.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="fourrc-pairs-") as tmp_name:
        tmp = Path(tmp_name)
        video = write_synthetic_video(tmp / "scene.mp4", seed=11, frames=a.frames, height=192, width=256)
        runs = [(t, b) for t in a.threads for b in a.budgets]
        servers, clients, bodies = {}, {}, {}
        try:
            for t, b in runs:
                env = {
                    "FOURRC_ORT_THREADS": str(t),
                    "FOURRC_TORCH_THREADS": str(t),
                    "FOURRC_BATCH_MOTION_PIXELS_PER_THREAD": str(b),
                    "FOURRC_ONNX_CACHE_DIR": str(a.onnx_cache),
                    "FOURRC_QUERY_RATE_PER_S": "0",
                }
                servers[t, b] = Server(env, tmp).__enter__()
                http = clients[t, b] = httpx.Client(base_url=servers[t, b].url, timeout=600)
                doc = upload_and_wait(http, video, a.frames, a.resolution)
                n = doc["frame_count"]
                bodies[t, b] = {
                    "video_id": doc["id"],
                    "pairs": [{"source": 0, "target": j} for j in range(1, n)],
                    "fields": ["motion"],
                }
                http.post("/query", json=bodies[t, b], headers={"Accept": "application/msgpack"}).raise_for_status()
            size, grid = doc["image_size"], doc["patch_grid"]
            client_ms = {k: [] for k in runs}
            head_ms = {k: [] for k in runs}
            for _ in range(a.repeats):
                for k in runs:
                    t0 = time.perf_counter()
                    r = clients[k].post("/query", json=bodies[k], headers={"Accept": "application/msgpack"})
                    client_ms[k].append((time.perf_counter() - t0) * 1000)
                    r.raise_for_status()
                    head_ms[k].append(parse_server_timing(r.headers["server-timing"])["motion"])
        finally:
            for c in clients.values():
                c.close()
            for s in servers.values():
                s.__exit__(None, None, None)

    pairs = len(bodies[runs[0]]["pairs"])
    print(
        f"\n## POST /query, source 0 to {pairs} targets (fields=motion), {size[0]}x{size[1]} frames, default model, "
        f"p50 of {a.repeats} interleaved rounds\n"
    )
    print(
        "| threads | motion pixels per thread | pairs per call | end to end ms | motion head ms | speed-up (end to end) |"
    )
    print("|---:|---:|---:|---:|---:|---:|")
    tokens = {"source_tokens": np.empty((1, 4, *grid, 0))}  # the motion feeds' shape, for the server's rule
    max_batch = Settings.model_fields["batch_max_size"].default  # the servers run with the default
    for t in a.threads:
        base = statistics.median(client_ms[t, a.budgets[0]])
        for b in a.budgets:
            e2e, head = statistics.median(client_ms[t, b]), statistics.median(head_ms[t, b])
            per_call = min(pairs, max_batch, pixel_budget(b * t, "source_tokens", PATCH_SIZE)(tokens))
            print(f"| {t} | {b} | {per_call} | {e2e:.1f} | {head:.1f} | {base / e2e:.2f}x |")


if __name__ == "__main__":
    main()
