"""Encode once vs query many: what a video costs to encode and what each query costs after.

    .venv/bin/python bench/query_vs_encode.py                        # tiny + small, 252 long side
    .venv/bin/python bench/query_vs_encode.py --presets tiny --frames 8 32 --repeats 40

For each preset a real server runs (uvicorn subprocess, embedded store and worker; `small` gets a
seeded random checkpoint written under .cache/bench-query/).  A synthetic 4:3 video (fourrc.synth)
is uploaded with N = 8 and N = 32 frames; the script reports the encode seconds the worker
measured (decode + encoder + store) and, over the same server in one run, the latency of
geometry queries (GET /query, fields=depth,points) and motion queries (GET /query to another
frame, fields=motion,points_target) as p50/p95 over --repeats sequential calls after warm-up,
msgpack responses.  Queries of the two videos are interleaved so load changes hit both alike.
The design promises that a query's cost does not grow with N: compare the motion rows.

Each response's ``Server-Timing`` header (``fourrc.server.timing``) gives, for the same calls, the
bare ONNX Runtime time of the head that answered (timed in the server's worker thread) and the
other stages (latent fetch, wait for the head, response rendering); the second table sets the
end-to-end p50 against the bare head's p50, the overhead a query pays on top of its head.  Each
query is timed with two clients, call by call: the SDK's transport (httpx) and a bare HTTP/1.1
keep-alive connection (``http.client``), the floor any client reaches; the difference is the
Python client's own cost per request, not the server's.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from http.client import HTTPConnection
from pathlib import Path
from urllib.parse import urlencode

import httpx

from fourrc.server.timing import parse as parse_server_timing

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from support import free_port, write_synthetic_video  # noqa: E402


def small_checkpoint(cache: Path) -> Path:
    import torch

    from fourrc.model import FourRC, ModelConfig
    from fourrc.model.checkpoint import save_checkpoint

    out = cache / "small-random"
    if not (out / "model.safetensors").exists():
        torch.manual_seed(0)
        save_checkpoint(FourRC(ModelConfig(preset="small", default_resolution=252)), out)
    return out


class Server:
    def __init__(self, env: dict[str, str], tmp: Path, uvicorn_args: tuple[str, ...] = ()):
        self.uvicorn_args = tuple(uvicorn_args)
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("FOURRC_")}
        self.env.update({"FOURRC_UPLOAD_DIR": str(tmp / "uploads"), "FOURRC_MAX_FRAMES": "64", **env})
        self.log = open(tmp / f"server-{self.port}.log", "wb")

    def __enter__(self):
        cmd = [
            sys.executable,
            "-m",
            "uvicorn",
            "--factory",
            "fourrc.server.app:create_app",
            "--host",
            "127.0.0.1",
            "--port",
            str(self.port),
            "--log-level",
            "warning",
            *self.uvicorn_args,
        ]
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=self.env, stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 1200
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise SystemExit(f"server exited; see {self.log.name}")
            try:
                r = httpx.get(self.url + "/readyz", timeout=5)
                if r.status_code == 200:
                    return self
                model_check = str(r.json().get("checks", {}).get("model", ""))
                if model_check.startswith("failed"):  # the model will not load: waiting cannot help
                    self.proc.terminate()
                    raise SystemExit(f"server not ready: {model_check}; see {self.log.name}")
            except (httpx.TransportError, ValueError):
                pass
            time.sleep(0.5)
        raise SystemExit("server not ready")

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait(30)


def upload_and_wait(http: httpx.Client, path: Path, frames: int, resolution: int) -> dict:
    r = http.post(
        "/videos",
        params={"max_frames": frames, "resolution": resolution},
        content=path.read_bytes(),
        headers={"Content-Type": "video/mp4"},
    )
    r.raise_for_status()
    vid = r.json()["id"]
    while True:
        doc = http.get(f"/videos/{vid}").json()
        if doc["status"] == "ready":
            return doc
        if doc["status"] == "failed":
            raise SystemExit(doc)
        time.sleep(0.1)


def pct(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def run_preset(
    preset: str,
    frame_counts: list[int],
    resolution: int,
    repeats: int,
    threads: int,
    tmp: Path,
    precision: str = "fp32",
    onnx_cache: Path = ROOT / ".cache" / "bench-query" / "onnx",
    uvicorn_args: tuple[str, ...] = (),
) -> None:
    env = {
        "FOURRC_ORT_THREADS": str(threads),
        "FOURRC_TORCH_THREADS": str(threads),
        "FOURRC_ONNX_CACHE_DIR": str(onnx_cache),
        "FOURRC_HEAD_PRECISION": precision,
        "FOURRC_QUERY_RATE_PER_S": "10000",  # two clients' queries back to back: above the default 50/s
    }
    if preset != "tiny":
        env["FOURRC_CHECKPOINT"] = str(small_checkpoint(ROOT / ".cache" / "bench-query"))
    videos = {}
    with (
        Server(env, tmp, uvicorn_args) as server,
        httpx.Client(base_url=server.url, timeout=300, headers={"Accept": "application/msgpack"}) as http,
    ):
        model = httpx.get(server.url + "/model").json()
        for n in frame_counts:
            path = write_synthetic_video(tmp / f"scene-{n}.mp4", seed=11, frames=n, height=192, width=256)
            doc = upload_and_wait(http, path, n, resolution)
            videos[n] = doc
        lat = {(n, kind): [] for n in frame_counts for kind in ("geometry", "motion")}
        raw_lat = {key: [] for key in lat}  # the same queries over a bare HTTP/1.1 connection
        stages = {key: [] for key in lat}  # Server-Timing of each timed call, ms per stage
        raw = HTTPConnection("127.0.0.1", server.port)
        for i in range(repeats + 3):
            for n in frame_counts:
                vid = videos[n]["id"]
                src = i % n
                for kind, params in (
                    ("geometry", {"fields": "depth,points"}),
                    ("motion", {"target": (src + n // 2) % n, "fields": "motion"}),  # the motion head alone
                ):
                    query = {"video_id": vid, "source": src, **params}
                    t0 = time.perf_counter()
                    r = http.get("/query", params=query)
                    r.raise_for_status()
                    t1 = time.perf_counter()
                    raw.request("GET", "/query?" + urlencode(query), headers={"Accept": "application/msgpack"})
                    rr = raw.getresponse()
                    if rr.status != 200 or len(rr.read()) != len(r.content):
                        raise SystemExit(f"raw HTTP query answered {rr.status}")
                    t2 = time.perf_counter()
                    if i >= 3:  # warm-up
                        lat[(n, kind)].append(t1 - t0)
                        raw_lat[(n, kind)].append(t2 - t1)
                        stages[(n, kind)].append(parse_server_timing(r.headers["server-timing"]))
    H, W = videos[frame_counts[0]]["image_size"]
    weights = "seeded random weights" if preset != "tiny" else ("trained" if model["trained"] else "untrained")
    print(
        f"\n## preset {preset} ({model['hash'][:10]}, {weights}), frames {H}x{W} "
        f"(patch grid {H // 14}x{W // 14}), {threads} thread(s), {repeats} queries each"
    )
    print("| N frames | encode s | geometry p50 / p95 ms | motion p50 / p95 ms | encode / motion p50 |")
    print("|---|---|---|---|---|")
    for n in frame_counts:
        enc = videos[n]["encode_seconds"]
        g, m = lat[(n, "geometry")], lat[(n, "motion")]
        print(
            f"| {n} | {enc:.2f} | {pct(g, 0.5) * 1e3:.1f} / {pct(g, 0.95) * 1e3:.1f} | "
            f"{pct(m, 0.5) * 1e3:.1f} / {pct(m, 0.95) * 1e3:.1f} | {enc / pct(m, 0.5):.0f}x |"
        )
    print("\nEnd to end (client) against the bare head (Server-Timing of the httpx calls), p50 ms:")
    print(
        "| N frames | query | end to end httpx | end to end HTTP | head | httpx / head | HTTP / head "
        "| fetch | queue | render | server total |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for n in frame_counts:
        for kind in ("geometry", "motion"):
            e2e = statistics.median(lat[(n, kind)]) * 1e3
            e2e_raw = statistics.median(raw_lat[(n, kind)]) * 1e3
            st = {
                k: statistics.median(d.get(k, 0.0) for d in stages[(n, kind)])
                for k in ("fetch", "queue", "render", "total")
            }
            head = statistics.median(d[kind] for d in stages[(n, kind)])
            print(
                f"| {n} | {kind} | {e2e:.1f} | {e2e_raw:.1f} | {head:.1f} | {e2e / head:.2f}x | "
                f"{e2e_raw / head:.2f}x | {st['fetch']:.2f} | "
                f"{st['queue']:.2f} | {st['render']:.2f} | {st['total']:.1f} |"
            )
    if len(frame_counts) >= 2:
        a, b = frame_counts[0], frame_counts[-1]
        ratio = statistics.median(lat[(b, "motion")]) / statistics.median(lat[(a, "motion")])
        print(
            f"motion query p50 at N={b} / N={a}: {ratio:.2f}  (encode grows {videos[b]['encode_seconds'] / videos[a]['encode_seconds']:.1f}x)"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--presets", nargs="+", default=["tiny", "small"])
    ap.add_argument("--frames", nargs="+", type=int, default=[8, 32])
    ap.add_argument("--resolution", type=int, default=252)
    ap.add_argument("--repeats", type=int, default=30)
    ap.add_argument(
        "--threads",
        type=int,
        default=0,
        help="FOURRC_ORT_THREADS and FOURRC_TORCH_THREADS (0: the server's automatic split)",
    )
    ap.add_argument("--head-precision", choices=("fp32", "int8"), default="fp32", help="FOURRC_HEAD_PRECISION")
    ap.add_argument("--onnx-cache", type=Path, default=ROOT / ".cache" / "bench-query" / "onnx")
    ap.add_argument(
        "--uvicorn",
        default="",
        help="extra uvicorn arguments, e.g. '--loop asyncio --http h11' (default: its auto choice)",
    )
    args = ap.parse_args()
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")
    with tempfile.TemporaryDirectory(prefix="fourrc-bench-") as tmp:
        for preset in args.presets:
            run_preset(
                preset,
                args.frames,
                args.resolution,
                args.repeats,
                args.threads,
                Path(tmp),
                args.head_precision,
                args.onnx_cache.resolve(),
                tuple(args.uvicorn.split()),
            )


if __name__ == "__main__":
    main()
