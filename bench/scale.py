"""What a smaller output (``scale``) saves: the geometry head and a geometry query at 1, 1/2, 1/4.

    .venv/bin/python bench/scale.py                                  # 112 and 252 px, 1 thread
    .venv/bin/python bench/scale.py --resolutions 252 --threads 2 --repeats 31 --onnx-cache DIR

The default model (the shipped checkpoint), its ONNX heads exported once into ``--onnx-cache``.

1. Bare ONNX Runtime: ``geometry.onnx`` (scale 1) and ``geometry_scaled.onnx`` at 1/2 and 1/4 on
   the model's own latents of a synthetic 4:3 scene (stored through fp16, as served), batch 1;
   one call of each scale in turn (1, 1/2, 1/4, 1, ...) so that a neighbour's load hits them
   alike; medians, and full / scaled.
2. End to end: a real server (uvicorn, embedded store and worker, ``--threads`` for ORT and torch)
   with a synthetic video per resolution; GET /query (fields=depth,points, msgpack) at each scale,
   interleaved; client p50 and the geometry head's p50 from the same calls' ``Server-Timing``.
3. /tracks: POST /videos/{id}/tracks with K points of the source frame to one target frame,
   against the dense motion query (GET /query, fields=motion) of the same pair, interleaved: what
   sparse points save, if anything, over the dense decode they are sampled from.
"""

from __future__ import annotations

import argparse
import os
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

from fourrc.server.timing import parse as parse_server_timing  # noqa: E402

SCALES = (1.0, 0.5, 0.25)


def median_ms(values: list[float]) -> float:
    return statistics.median(values) * 1e3


def bare_heads(export_dir: Path, model, info, resolutions: list[int], threads: int, repeats: int) -> None:
    from fourrc.export import load_heads, output_grid
    from fourrc.export.quantize import CHECK_SEED, head_feeds, scene_latents

    heads = load_heads(export_dir, info.hash, threads=threads)
    print(f"\n## bare ONNX Runtime geometry head, batch 1, {threads} thread(s), median of {repeats} rounds")
    print("| frame | patch grid | scale | maps | ms | full / scaled |")
    print("|---|---|---:|---|---:|---:|")
    for res in resolutions:
        feeds = head_feeds(scene_latents(model, CHECK_SEED, frames=4, resolution=res))["geometry"]
        h, w = feeds[0]["patch_tokens"].shape[2:4]
        grids = {s: output_grid(1, h, w, round(1 / s)) for s in SCALES}
        times = {s: [] for s in SCALES}
        for i in range(repeats + 2):
            for s in SCALES:
                feed = feeds[i % len(feeds)]
                t0 = time.perf_counter()
                if s == 1.0:
                    heads.geometry.run(feed)
                else:
                    heads.geometry_scaled.run({**feed, "output_grid": grids[s]})
                if i >= 2:  # warm-up
                    times[s].append(time.perf_counter() - t0)
        full = median_ms(times[1.0])
        for s in SCALES:
            k = int(round(1 / s))
            print(
                f"| {14 * w}x{14 * h} | {h}x{w} | {s:g} | {14 * h // k}x{14 * w // k} | "
                f"{median_ms(times[s]):.1f} | {full / median_ms(times[s]):.2f}x |"
            )


def end_to_end(export_cache: Path, resolutions: list[int], threads: int, repeats: int, points: int, tmp: Path):
    env = {
        "FOURRC_ORT_THREADS": str(threads),
        "FOURRC_TORCH_THREADS": str(threads),
        "FOURRC_ONNX_CACHE_DIR": str(export_cache),
    }
    with (
        Server(env, tmp) as server,
        httpx.Client(base_url=server.url, timeout=300, headers={"Accept": "application/msgpack"}) as http,
    ):
        videos = {}
        for res in resolutions:
            path = write_synthetic_video(tmp / f"scene-{res}.mp4", seed=11, frames=8, height=192, width=256)
            videos[res] = upload_and_wait(http, path, 8, res)
        print(f"\n## GET /query fields=depth,points over HTTP (msgpack), {threads} thread(s), p50 of {repeats}")
        print("| frame | scale | end to end ms | geometry head ms | full / scaled (end to end) | (head) |")
        print("|---|---:|---:|---:|---:|---:|")
        for doc in videos.values():
            e2e = {s: [] for s in SCALES}
            head = {s: [] for s in SCALES}
            for i in range(repeats + 3):
                for s in SCALES:
                    t0 = time.perf_counter()
                    r = http.get(
                        "/query", params={"video_id": doc["id"], "source": i % 8, "fields": "depth,points", "scale": s}
                    )
                    r.raise_for_status()
                    if i >= 3:
                        e2e[s].append(time.perf_counter() - t0)
                        st = parse_server_timing(r.headers["server-timing"])
                        head[s].append(st.get("geometry", st.get("geometry_scaled", 0.0)) / 1e3)
            H, W = doc["image_size"]
            for s in SCALES:
                print(
                    f"| {W}x{H} | {s:g} | {median_ms(e2e[s]):.1f} | {median_ms(head[s]):.1f} | "
                    f"{median_ms(e2e[1.0]) / median_ms(e2e[s]):.2f}x | {median_ms(head[1.0]) / median_ms(head[s]):.2f}x |"
                )
        print(
            f"\n## /tracks with K = {points} points to one target vs the dense motion query of the pair, p50 of {repeats}"
        )
        print(
            "| frame | tracks ms | motion query ms | tracks / query | motion head ms (tracks, query) "
            "| tracks' geometry head ms | motion query at scale 0.25 ms |"
        )
        print("|---|---:|---:|---:|---|---:|---:|")
        rng = np.random.default_rng(0)
        for doc in videos.values():
            H, W = doc["image_size"]
            xy = np.stack([rng.uniform(0, W - 1, points), rng.uniform(0, H - 1, points)], -1).tolist()
            lat = {"tracks": [], "query": [], "quarter": []}
            head = {"tracks": [], "query": [], "quarter": []}
            geometry = []  # /tracks also runs the geometry head (its base points)
            for i in range(repeats + 3):
                src, tgt = i % 8, (i + 4) % 8
                calls = {
                    "tracks": (
                        "POST",
                        f"/videos/{doc['id']}/tracks",
                        {"json": {"source": src, "points": xy, "targets": [tgt]}},
                    ),
                    "query": (
                        "GET",
                        "/query",
                        {"params": {"video_id": doc["id"], "source": src, "target": tgt, "fields": "motion"}},
                    ),
                    "quarter": (  # the motion head decodes the full frame at every scale
                        "GET",
                        "/query",
                        {
                            "params": {
                                "video_id": doc["id"],
                                "source": src,
                                "target": tgt,
                                "fields": "motion",
                                "scale": 0.25,
                            }
                        },
                    ),
                }
                for name, (method, url, kw) in calls.items():
                    t0 = time.perf_counter()
                    r = http.request(method, url, **kw)
                    r.raise_for_status()
                    if i >= 3:
                        lat[name].append(time.perf_counter() - t0)
                        st = parse_server_timing(r.headers["server-timing"])
                        head[name].append(st.get("motion", 0.0) / 1e3)
                        if name == "tracks":
                            geometry.append(st.get("geometry", 0.0) / 1e3)
            print(
                f"| {W}x{H} | {median_ms(lat['tracks']):.1f} | {median_ms(lat['query']):.1f} | "
                f"{median_ms(lat['tracks']) / median_ms(lat['query']):.2f} | "
                f"{median_ms(head['tracks']):.1f}, {median_ms(head['query']):.1f} | {median_ms(geometry):.1f} | "
                f"{median_ms(lat['quarter']):.1f} |"
            )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolutions", type=int, nargs="+", default=[112, 252])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=21)
    ap.add_argument("--points", type=int, default=256, help="K of the /tracks comparison")
    ap.add_argument("--onnx-cache", type=Path, default=ROOT / ".cache" / "bench-scale")
    ap.add_argument("--skip-server", action="store_true", help="only the bare heads")
    args = ap.parse_args(argv)

    import torch

    from fourrc.export import ensure_export
    from fourrc.model.default import load_default_model

    torch.set_num_threads(args.threads)
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")
    model, info = load_default_model()
    export_dir = ensure_export(model, info, args.onnx_cache)
    bare_heads(export_dir, model, info, args.resolutions, args.threads, args.repeats)
    if not args.skip_server:
        with tempfile.TemporaryDirectory(prefix="fourrc-bench-scale-") as tmp:
            end_to_end(args.onnx_cache, args.resolutions, args.threads, args.repeats, args.points, Path(tmp))
    print(f"load average at the end: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
