"""Load: many clients issuing mixed geometry / motion / track queries against several ready videos
while an encode runs.  Prints throughput, p50/p95/p99 latency per kind of query, errors, and the
batch sizes the server's head batchers formed (from its /metrics).

    python bench/load.py                     # starts its own embedded server on loopback
    python bench/load.py --url http://127.0.0.1:8000 --api-key KEY

Bounded in requests (--requests) and seconds (--seconds); loopback addresses only.  Not a test:
the figures depend on the machine (its core count is printed with them).
"""

from __future__ import annotations

import argparse
import asyncio
import ipaddress
import os
import random
import socket
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path
from urllib.parse import urlparse

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RESOLUTION = 112
FRAMES = 8


def loopback_only(url: str) -> None:
    host = urlparse(url).hostname or ""
    if host == "localhost":
        return
    try:
        if ipaddress.ip_address(host).is_loopback:
            return
    except ValueError:
        pass
    sys.exit(f"bench/load.py sends traffic to loopback addresses only, not {host!r}")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def write_video(path: Path, seed: int, frames: int, height: int = 96, width: int = 128) -> Path:
    import cv2

    from fourrc.synth import generate_scene

    scene = generate_scene(seed, frames, height, width)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 12.0, (width, height))
    for rgb in scene.rgb:
        writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    writer.release()
    return path


def start_server(
    tmp: Path,
    threads: int,
    ort_threads: int | None = None,
    torch_threads: int | None = None,
    precision: str = "fp32",
    batch_wait_ms: float | None = None,
    uvicorn_args: tuple[str, ...] = (),
) -> tuple[subprocess.Popen, str]:
    port = free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
    env.update(
        {
            "FOURRC_UPLOAD_DIR": str(tmp / "uploads"),
            "FOURRC_QUERY_RATE_PER_S": "0",
            "FOURRC_ONNX_CACHE_DIR": os.environ.get("FOURRC_ONNX_CACHE_DIR", str(ROOT / ".cache" / "test-onnx")),
            "FOURRC_ORT_THREADS": str(threads if ort_threads is None else ort_threads),
            "FOURRC_TORCH_THREADS": str(threads if torch_threads is None else torch_threads),
            "FOURRC_HEAD_PRECISION": precision,
        }
    )
    if batch_wait_ms is not None:
        env["FOURRC_BATCH_MAX_WAIT_MS"] = str(batch_wait_ms)
    log = open(tmp / "server.log", "wb")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "uvicorn",
            "--factory",
            "fourrc.server.app:create_app",
            "--host",
            "127.0.0.1",
            "--port",
            str(port),
            "--log-level",
            "warning",
            *uvicorn_args,
        ],
        cwd=ROOT,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 900
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            sys.exit(f"server exited; see {tmp / 'server.log'}")
        try:
            if httpx.get(url + "/readyz", timeout=2).status_code == 200:
                return proc, url
        except httpx.TransportError:
            pass
        time.sleep(0.5)
    proc.terminate()
    sys.exit("server not ready")


def histogram(text: str, name: str) -> dict[str, dict[str, float]]:
    """{head: {le: cumulative count, "sum": s, "count": n}} of a Prometheus histogram."""
    out: dict[str, dict[str, float]] = defaultdict(dict)
    for line in text.splitlines():
        if not line.startswith(name):
            continue
        metric, value = line.rsplit(" ", 1)
        labels = dict(p.split("=", 1) for p in metric[metric.find("{") + 1 : metric.rfind("}")].split(",") if "=" in p)
        head = labels.get("head", "").strip('"')
        if metric.startswith(name + "_bucket"):
            out[head][labels["le"].strip('"')] = float(value)
        elif metric.startswith(name + "_sum"):
            out[head]["sum"] = float(value)
        elif metric.startswith(name + "_count"):
            out[head]["count"] = float(value)
    return out


def batch_report(before: str, after: str) -> list[str]:
    b, a = histogram(before, "fourrc_head_batch_size"), histogram(after, "fourrc_head_batch_size")
    lines = []
    for head in sorted(a):
        calls = a[head].get("count", 0) - b.get(head, {}).get("count", 0)
        if calls <= 0:
            continue
        items = a[head].get("sum", 0) - b.get(head, {}).get("sum", 0)
        les = sorted((k for k in a[head] if k not in ("sum", "count")), key=lambda k: float(k))
        prev, dist = 0.0, []
        for le in les:  # per-bucket counts of this run
            cum = a[head][le] - b.get(head, {}).get(le, 0.0)
            if cum - prev > 0:
                dist.append(f"<={le}: {int(cum - prev)}")
            prev = cum
        lines.append(
            f"  {head:8s} {int(calls):5d} calls, {int(items):6d} items, mean batch {items / calls:.2f}  "
            f"[{', '.join(dist)}]"
        )
    return lines


async def wait_ready(http: httpx.AsyncClient, vid: str, timeout: float = 600) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        doc = (await http.get(f"/videos/{vid}")).json()
        if doc["status"] in ("ready", "failed"):
            return doc
        await asyncio.sleep(0.2)
    raise TimeoutError(vid)


async def main(args) -> None:
    tmp = Path(tempfile.mkdtemp(prefix="fourrc-load-"))
    proc = None
    url = args.url
    if url is None:
        proc, url = start_server(
            tmp,
            args.threads,
            args.ort_threads,
            args.torch_threads,
            args.head_precision,
            args.batch_wait_ms,
            tuple(args.uvicorn.split()),
        )
    loopback_only(url)
    headers = {"Authorization": f"Bearer {args.api_key}"} if args.api_key else {}
    limits = httpx.Limits(max_connections=args.clients + 4, max_keepalive_connections=args.clients + 4)
    try:
        async with httpx.AsyncClient(base_url=url, headers=headers, timeout=120, limits=limits) as http:
            vids = []
            for seed in range(args.videos):
                path = write_video(tmp / f"v{seed}.mp4", seed + 1, FRAMES)
                r = await http.post(
                    "/videos",
                    params={"max_frames": FRAMES, "resolution": RESOLUTION},
                    content=path.read_bytes(),
                    headers={"Content-Type": "video/mp4"},
                )
                r.raise_for_status()
                vids.append(r.json()["id"])
            for vid in vids:
                assert (await wait_ready(http, vid))["status"] == "ready"
            # the encode that runs during the load
            bikes = ROOT / "tests" / "data" / "bikes.mp4"
            long_path = bikes if bikes.exists() else write_video(tmp / "long.mp4", 99, 120)
            r = await http.post(
                "/videos",
                params={"max_frames": 32, "resolution": 252, "start": random.random()},
                content=long_path.read_bytes(),
                headers={"Content-Type": "video/mp4"},
            )
            r.raise_for_status()
            encoding = r.json()["id"]
            metrics_before = (await http.get("/metrics")).text

            latencies: dict[str, list[float]] = defaultdict(list)
            errors: Counter = Counter()
            sent = 0
            stop_at = time.monotonic() + args.seconds
            rng = random.Random(0)
            xy = np.stack(np.meshgrid(np.linspace(5, 100, 8), np.linspace(5, 75, 8)), -1).reshape(-1, 2).tolist()

            def next_request():
                vid = rng.choice(vids)
                kind = rng.choices(["geometry", "motion", "tracks"], weights=[4, 4, 2])[0]
                s = rng.randrange(FRAMES)
                if kind == "geometry":
                    return kind, http.get("/query", params={"video_id": vid, "source": s, "fields": "depth,points"})
                if kind == "motion":
                    t = (s + rng.randrange(1, FRAMES)) % FRAMES
                    return kind, http.get(
                        "/query", params={"video_id": vid, "source": s, "target": t, "fields": "motion,points_target"}
                    )
                targets = rng.sample(range(FRAMES), 4)
                return kind, http.post(f"/videos/{vid}/tracks", json={"source": s, "points": xy, "targets": targets})

            async def client():
                nonlocal sent
                while sent < args.requests and time.monotonic() < stop_at:
                    sent += 1
                    kind, call = next_request()
                    t0 = time.perf_counter()
                    try:
                        r = await call
                        status = r.status_code
                    except httpx.HTTPError as exc:
                        status = type(exc).__name__
                    dt = time.perf_counter() - t0
                    if status == 200:
                        latencies[kind].append(dt)
                    else:
                        errors[f"{kind} {status}"] += 1

            started = time.perf_counter()
            status_during = (await http.get(f"/videos/{encoding}")).json()["status"]
            await asyncio.gather(*(client() for _ in range(args.clients)))
            elapsed = time.perf_counter() - started
            status_after = (await http.get(f"/videos/{encoding}")).json()["status"]
            metrics_after = (await http.get("/metrics")).text
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(30)

    every = [x for v in latencies.values() for x in v]
    ok = len(every)
    print(
        f"fourrc load: {url}  cores: {os.cpu_count()}  clients: {args.clients}  videos: {args.videos} "
        f"x {FRAMES} frames at {RESOLUTION}  ORT/torch threads: "
        f"{f'{args.ort_threads if args.ort_threads is not None else args.threads}/' if proc else 'server default'}"
        f"{(args.torch_threads if args.torch_threads is not None else args.threads) if proc else ''}  "
        f"heads: {args.head_precision if proc else 'server default'}  "
        f"batch wait: {f'{args.batch_wait_ms} ms' if proc and args.batch_wait_ms is not None else 'server default'}"
    )
    print(f"encode during the load: {status_during} at the start, {status_after} at the end")
    print(
        f"requests: {sent} sent in {elapsed:.1f} s, {ok} ok, {sum(errors.values())} errors -> {ok / elapsed:.1f} ok/s"
    )

    def pct(xs):
        a = np.asarray(xs) * 1000
        return f"p50 {np.percentile(a, 50):7.1f} ms  p95 {np.percentile(a, 95):7.1f} ms  p99 {np.percentile(a, 99):7.1f} ms"

    for kind in ("geometry", "motion", "tracks"):
        if latencies[kind]:
            print(f"  {kind:9s} {len(latencies[kind]):5d} ok  {pct(latencies[kind])}")
    if every:
        print(f"  {'all':9s} {ok:5d} ok  {pct(every)}")
    print("errors:", dict(errors) if errors else "none")
    print("head batches formed during the load:")
    for line in batch_report(metrics_before, metrics_after):
        print(line)


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--url", default=None, help="a running server (loopback); default: start an embedded one")
    p.add_argument("--api-key", default=os.environ.get("FOURRC_API_KEY"))
    p.add_argument("--clients", type=int, default=32)
    p.add_argument("--videos", type=int, default=3)
    p.add_argument("--requests", type=int, default=1500, help="stop after this many requests")
    p.add_argument("--seconds", type=float, default=60, help="stop after this many seconds")
    p.add_argument(
        "--threads",
        type=int,
        default=0,
        help="ORT/torch threads of the started server (0 = its automatic split, FOURRC_ORT_THREADS)",
    )
    p.add_argument(
        "--ort-threads", type=int, default=None, help="the started server's ORT threads (default: --threads)"
    )
    p.add_argument("--torch-threads", type=int, default=None, help="its encoder's torch threads (default: --threads)")
    p.add_argument("--head-precision", choices=("fp32", "int8"), default="fp32", help="FOURRC_HEAD_PRECISION")
    p.add_argument("--batch-wait-ms", type=float, default=None, help="FOURRC_BATCH_MAX_WAIT_MS (default: the server's)")
    p.add_argument(
        "--uvicorn",
        default="",
        help="extra uvicorn arguments of the started server, e.g. '--loop asyncio --http h11' (default: its auto choice)",
    )
    asyncio.run(main(p.parse_args()))
