"""fourrc against the official 4RC code, in one run: the official ``Arc`` forward vs one ``POST /query``.

    .venv/bin/python bench/vs_official.py --reference DIR \
        [--python PY] [--frames 8 --height 196 --width 252] [--repeats 3] [--threads 2] [--json PATH]

``--reference DIR`` is a checkout of the official code with its harness (``reference_4rc.py``, see
``scripts/compare_4rc.py``); ``--python`` its virtualenv's interpreter (default
``$FOURRC_4RC_REFERENCE_PYTHON``).  The official code only runs in subprocesses of that venv;
fourrc never imports it.

1. Seeded 8-bit frames (``compare_4rc.seeded_images``), N x 3 x H x W.  ``compare_4rc.run_reference``
   runs the official forward on them once and writes its seeded random weights in the hub layout
   (``--preset small``: ViT-S width); its outputs are kept for a numerical check of the answers.
2. **Official**: ``bench/official_forward.py`` in the reference venv builds ``Arc``, loads those
   weights and times ``Arc.forward`` (eval, fp32, ``torch.no_grad``, its default output
   conversion; ``--threads`` torch threads) on the N frames with source / query frame
   ``--source``: encoder, geometry of every frame and motion of the source to every frame's time.
   One warm-up call, then one timed call per round.
3. **fourrc**: a real server (uvicorn subprocess, embedded store and worker,
   ``FOURRC_CHECKPOINT`` = the same weights, which load as the released layout;
   ``FOURRC_ORT_THREADS`` = ``FOURRC_TORCH_THREADS`` = ``--threads``) per head precision
   (``--head-precisions``, default fp32 and int8: ``FOURRC_HEAD_PRECISION``).  The same frames
   are uploaded as a lossless video (FFV1 in mp4) of exactly W x H at ``resolution = max(H, W)``;
   the bench fails unless the server reports N frames of the processed size H x W and serves back
   the very pixels the official forward saw.  After the encode (its seconds as the worker measured
   them are reported) and one warm-up query, each round times ONE ``POST /query`` (msgpack) that
   asks source ``--source`` for every other frame as target, default fields (depth, depth_conf,
   extrinsics, intrinsics, points, motion, motion_conf, points_target): client wall time from
   sending the request to having the whole body.

The official and fourrc calls are interleaved round by round (the order rotated each round) so
that the machine's load hits them alike; each figure is the median over ``--repeats`` rounds,
with the minimum and the per-round ratios beside it (on a busy machine the official forward,
torch's OpenMP pool, can slow down far more than fourrc's ONNX Runtime: a warning says when its
rounds differ by more than 1.3x).  The seeded checkpoint and the ONNX heads exported from it are
kept under ``--cache`` (the first run exports them: minutes; later runs start in seconds).
Each timed call also records how many cores *other* processes used meanwhile (``/proc``); on a
shared machine ``--max-other-cores X`` keeps only the rounds where that stayed <= X and runs
busier ones again (at most ``--max-rounds``).
Printed: official forward s, fourrc query s, ratio fourrc / official (the target of issue 22:
<= 0.33x), the encode s, the split of the query (``Server-Timing`` when the server sends it, and
the head seconds from ``/metrics``), the official forward's split by module, and the largest
relative difference of fourrc's answers from the official outputs (world frame of frame 0, see
``scripts/compare_4rc.py``; fourrc's latents are stored as fp16).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BENCH = Path(__file__).resolve().parent
sys.path.insert(0, str(BENCH))
sys.path.insert(0, str(ROOT / "scripts"))

import compare_4rc as compare  # noqa: E402
from query_vs_encode import Server, upload_and_wait  # noqa: E402  (also puts tests/ on the path)
from support import metric_value  # noqa: E402

from fourrc.server.timing import parse as parse_server_timing  # noqa: E402

DRIVER = BENCH / "official_forward.py"
HEADS = ("camera", "geometry", "motion")
TARGET_RATIO = 0.33  # issue 22: fourrc answers in at most 0.33x of the official forward


# ---------------------------------------------------------------------------------- inputs


def to_uint8_frames(images: np.ndarray) -> np.ndarray:
    """(S, 3, H, W) in [0, 1], already 8-bit -> (S, H, W, 3) uint8 RGB, exactly."""
    frames = np.round(images * 255).astype(np.uint8).transpose(0, 2, 3, 1)
    assert np.array_equal(frames.transpose(0, 3, 1, 2).astype(np.float32) / 255, images), "frames are not 8-bit"
    return np.ascontiguousarray(frames)


def write_lossless_video(path: Path, frames: np.ndarray, fps: float = 10.0) -> Path:
    """(S, H, W, 3) uint8 RGB -> an FFV1 mp4 that decodes to exactly these pixels (checked)."""
    import cv2

    S, H, W, _ = frames.shape
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"FFV1"), fps, (W, H))
    if not writer.isOpened():
        raise SystemExit("OpenCV cannot write FFV1 video here: a lossless upload is needed")
    for rgb in frames:
        writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    writer.release()
    cap, back = cv2.VideoCapture(str(path)), []
    while True:
        ok, bgr = cap.read()
        if not ok:
            break
        back.append(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
    cap.release()
    if len(back) != S or not np.array_equal(np.stack(back), frames):
        raise SystemExit(f"{path}: the video does not decode to the frames written ({len(back)} of {S} frames)")
    return path


def cached_checkpoint(fresh: Path, kept: Path) -> Path:
    """The checkpoint the harness just wrote, kept under ``kept`` on the first run and reused after.

    ``safetensors.torch.save_model`` writes the same tensors with a header whose metadata order
    changes from run to run, so every fresh copy of the same weights has another fourrc checkpoint
    hash, and the server would export its ONNX heads again (minutes).  The kept copy is replaced
    when its tensors differ from the fresh ones (another harness, another seed rule)."""
    if (kept / "model.safetensors").is_file() and not same_tensors(
        kept / "model.safetensors", fresh / "model.safetensors"
    ):
        print(f"{kept}: not the harness's weights any more; replaced", flush=True)
        shutil.rmtree(kept)
    if not (kept / "model.safetensors").is_file():
        part = kept.with_name(kept.name + f".part-{os.getpid()}")
        shutil.rmtree(part, ignore_errors=True)
        shutil.copytree(fresh, part)
        try:
            part.rename(kept)
        except OSError:  # another run kept its copy first
            shutil.rmtree(part, ignore_errors=True)
    return kept


def same_tensors(a: Path, b: Path) -> bool:
    from safetensors import safe_open

    with safe_open(str(a), "np") as x, safe_open(str(b), "np") as y:
        if set(x.keys()) != set(y.keys()):
            return False
        return all(np.array_equal(x.get_tensor(k), y.get_tensor(k)) for k in x.keys())


class CpuWatch:
    """CPU time the machine spent outside this bench's processes during an interval, in cores
    (Linux /proc; NaN elsewhere): how much of the timed call's machine someone else was using.
    Niced processes count too: with the kernel's autogroups, a niced process of another session
    still gets its fair share of the cores.  ``own`` after ``stop()``: the cores each of the
    bench's named processes used meanwhile (a side that should be idle shows here if it is not)."""

    TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100

    def __init__(self, pids: dict[str, int]):
        self.pids = pids
        self._start: tuple[float, float, dict[str, float]] | None = None
        self.own: dict[str, float] = {}

    def _sample(self) -> tuple[float, float, dict[str, float]]:
        try:
            with open("/proc/stat") as f:
                v = [int(x) for x in f.readline().split()[1:9]]
            busy = v[0] + v[1] + v[2] + v[5] + v[6] + v[7]  # user nice system irq softirq steal
            own = {}
            for name, pid in self.pids.items():
                with open(f"/proc/{pid}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                own[name] = (int(fields[11]) + int(fields[12])) / self.TICK  # utime, stime (all threads)
            return time.perf_counter(), busy / self.TICK, own
        except (OSError, ValueError, IndexError):
            return time.perf_counter(), float("nan"), {}

    def start(self) -> None:
        self._start = self._sample()

    def stop(self) -> float:
        t1, busy1, own1 = self._sample()
        t0, busy0, own0 = self._start
        dt = max(t1 - t0, 1e-9)
        self.own = {k: (own1[k] - own0[k]) / dt for k in own1 if k in own0}
        if len(self.own) != len(self.pids):
            return float("nan")
        return max(0.0, (busy1 - busy0) / dt - sum(self.own.values()))


# ---------------------------------------------------------------------------- official side


class Official:
    """``bench/official_forward.py`` in the reference venv (started at once, ``wait_ready()`` before
    the first ``run()``): one timed ``Arc.forward`` per ``run()``."""

    def __init__(
        self, python: str, reference: Path, checkpoint: Path, images: Path, preset: str, seed: int, query: int,
        threads: int, log: Path,
    ):  # fmt: skip
        env = {**os.environ, "OMP_NUM_THREADS": str(threads), "MKL_NUM_THREADS": str(threads)}
        cmd = [python, str(DRIVER), "--reference", str(reference), "--checkpoint", str(checkpoint),
               "--images", str(images), "--preset", preset, "--seed", str(seed), "--query", str(query),
               "--threads", str(threads)]  # fmt: skip
        self.log = open(log, "w")
        self.proc = subprocess.Popen(
            cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, text=True, env=env
        )
        self.info: dict | None = None

    def wait_ready(self) -> dict:
        """Blocks until the driver has loaded the model and run its warm-up forward."""
        info = self._answer()
        if not info.get("ready"):
            raise SystemExit(f"official driver did not start: {info}")
        self.info = info
        return info

    def _answer(self) -> dict:
        line = self.proc.stdout.readline()
        if not line:
            self.proc.wait(10)
            raise SystemExit(
                f"official driver exited ({self.proc.returncode}); see {self.log.name}:\n{_tail(self.log.name)}"
            )
        return json.loads(line)

    def run(self) -> dict:
        self.proc.stdin.write("run\n")
        self.proc.stdin.flush()
        out = self._answer()
        if "seconds" not in out:
            raise SystemExit(f"official driver: {out}")
        return out

    def close(self) -> None:
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write("quit\n")
                self.proc.stdin.close()
                self.proc.wait(30)
            except (OSError, subprocess.TimeoutExpired):
                self.proc.kill()
                self.proc.wait(10)
        self.log.close()


def _tail(path: str, n: int = 3000) -> str:
    return Path(path).read_text(errors="replace")[-n:]


# ------------------------------------------------------------------------------ fourrc side


def head_metrics(text: str) -> dict[str, float]:
    """Cumulative head seconds and calls, and the batch endpoint's seconds, from /metrics."""
    out = {}
    for head in HEADS:
        out[f"{head}_s"] = metric_value(text, "fourrc_head_seconds_sum", f'head="{head}"')
        out[f"{head}_calls"] = metric_value(text, "fourrc_head_calls_total", f'head="{head}"')
        out[f"{head}_items"] = metric_value(text, "fourrc_head_batch_size_sum", f'head="{head}"')
    out["endpoint_s"] = metric_value(text, "fourrc_query_seconds_sum", 'endpoint="batch"')
    return out


class Fourrc:
    """One fourrc server (one head precision) with the video uploaded and encoded."""

    def __init__(self, precision: str, env: dict[str, str], tmp: Path):
        self.precision = precision
        self.server = Server({**env, "FOURRC_HEAD_PRECISION": precision}, tmp)
        self.http: httpx.Client | None = None

    def __enter__(self):
        failed: list[str] = []
        stop = threading.Event()

        def watchdog() -> None:
            """A start-up that failed for good (readyz: ``failed: ...``) stops the server at once,
            instead of ``Server`` waiting out its deadline for a readiness that cannot come."""
            while not stop.wait(1.0):
                try:
                    checks = httpx.get(self.server.url + "/readyz", timeout=5).json().get("checks", {})
                except (httpx.HTTPError, ValueError):
                    continue
                bad = [f"{k}: {v}" for k, v in checks.items() if str(v).startswith("failed")]
                proc = getattr(self.server, "proc", None)
                if bad and proc is not None:
                    failed.extend(bad)
                    proc.terminate()
                    return

        guard = threading.Thread(target=watchdog, daemon=True)
        guard.start()
        try:
            self.server.__enter__()
        except BaseException as exc:  # not ready in time, or exited: leave no server behind
            proc = getattr(self.server, "proc", None)
            if proc is not None and proc.poll() is None:
                proc.terminate()
                proc.wait(30)
            if failed:
                raise SystemExit(f"fourrc server ({self.precision}) failed to start: {'; '.join(failed)}") from exc
            raise
        finally:
            stop.set()
            guard.join()
        self.http = httpx.Client(base_url=self.server.url, timeout=600, headers={"Accept": "application/msgpack"})
        return self

    def __exit__(self, *exc):
        if self.http is not None:
            self.http.close()
        self.server.__exit__(*exc)

    def check_model(self) -> dict:
        model = self.http.get("/model").json()
        if model.get("format") != "4rc":
            raise SystemExit(f"the server loaded the checkpoint as {model.get('format')!r}, not the released layout")
        if model.get("head_precision", "fp32") != self.precision:
            raise SystemExit(f"the server answers with {model.get('head_precision')} heads, not {self.precision}")
        return model

    def upload(self, video: Path, frames: np.ndarray) -> dict:
        S, H, W, _ = frames.shape
        doc = upload_and_wait(self.http, video, S, max(H, W))
        got = (doc["frame_count"], doc["image_size"])
        if got != (S, [H, W]):
            raise SystemExit(
                f"fourrc processed the upload as {got[0]} frames of {got[1]}, the official forward ran on "
                f"{S} frames of [{H}, {W}]: the comparison would not be of the same work"
            )
        self.video = doc
        self.check_pixels(frames)
        return doc

    def check_pixels(self, frames: np.ndarray) -> None:
        """The frames as the encoder saw them (GET /videos/{id}/frames/{i}, PNG) equal the official input."""
        import cv2

        for i, want in enumerate(frames):
            r = self.http.get(f"/videos/{self.video['id']}/frames/{i}", params={"format": "png"})
            r.raise_for_status()
            bgr = cv2.imdecode(np.frombuffer(r.content, np.uint8), cv2.IMREAD_COLOR)
            got = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
            if got.shape != want.shape or not np.array_equal(got, want):
                diff = np.abs(got.astype(int) - want.astype(int)).max() if got.shape == want.shape else got.shape
                raise SystemExit(f"frame {i} as fourrc's encoder saw it differs from the official input ({diff})")

    def body(self, source: int) -> dict:
        n = self.video["frame_count"]
        return {
            "video_id": self.video["id"],
            "pairs": [{"source": source, "target": t} for t in range(n) if t != source],
        }

    def query(self, source: int) -> tuple[float, httpx.Response, dict[str, float]]:
        """One timed POST /query; (seconds, response, head / endpoint seconds from /metrics)."""
        before = head_metrics(self.http.get("/metrics").text)
        body = self.body(source)
        t0 = time.perf_counter()
        r = self.http.post("/query", json=body)
        seconds = time.perf_counter() - t0
        r.raise_for_status()
        after = head_metrics(self.http.get("/metrics").text)
        return seconds, r, {k: after[k] - before[k] for k in after}


def decode_results(r: httpx.Response) -> list[dict]:
    import msgpack

    from fourrc import arrays

    return arrays.decode_tree(msgpack.unpackb(r.content))["results"]


def diffs_vs_official(results: list[dict], ref: dict[str, np.ndarray], source: int) -> dict[str, float]:
    """Max relative difference of fourrc's answers from the official outputs (both in frame 0's camera)."""
    theirs = compare.official_in_frame0(ref)
    targets = [r["target"] for r in results]
    first = results[0]["fields"]

    def rel(ours, official) -> float:
        ours = np.asarray(ours)
        return compare.max_rel(ours, np.asarray(official).reshape(ours.shape))

    return {
        "depth": rel(first["depth"], theirs["depth"][source]),
        "points": rel(first["points"], theirs["points"][source]),
        "extrinsics": rel(first["extrinsics"], theirs["extrinsics"][source]),
        "motion": rel(np.stack([r["fields"]["motion"] for r in results]), theirs["motion"][targets]),
        "motion_conf": rel(np.stack([r["fields"]["motion_conf"] for r in results]), theirs["motion_conf"][targets]),
    }


# ------------------------------------------------------------------------------------- run


def med(values: list[float]) -> float:
    return float(statistics.median(values))


def run(a) -> dict:
    N, H, W, src = a.frames, a.height, a.width, a.source
    if H % 14 or W % 14:
        raise SystemExit(f"{H}x{W}: both sides must be multiples of 14 (the patch size)")
    if not 0 <= src < N or N < 2:
        raise SystemExit("need N >= 2 frames and 0 <= source < N")
    python = compare.reference_python(a.python)
    reference = a.reference.resolve()
    load_start = os.getloadavg()
    images = compare.seeded_images(N, H, W, a.seed)
    frames = to_uint8_frames(images)
    cache = a.cache.resolve()
    with tempfile.TemporaryDirectory(prefix="fourrc-vs-official-") as tmp_name:
        tmp = Path(tmp_name)
        print(f"official harness: {reference} ({python}); weights: preset {a.preset}, seed {a.seed}", flush=True)
        fresh, ref = compare.run_reference(reference, python, a.preset, images, src, a.seed, tmp / "reference")
        ckpt = cached_checkpoint(fresh, cache / f"checkpoint-{a.preset}-seed{a.seed}")
        video = write_lossless_video(tmp / "frames.mp4", frames)
        env = {
            "FOURRC_CHECKPOINT": str(ckpt),
            "FOURRC_ORT_THREADS": str(a.threads),
            "FOURRC_TORCH_THREADS": str(a.threads),
            "FOURRC_ONNX_CACHE_DIR": str(cache / "onnx"),
            "FOURRC_QUERY_RATE_PER_S": "0",
            "FOURRC_MAX_RESOLUTION": str(max(518, H, W)),
        }
        servers: list[Fourrc] = []
        with contextlib.ExitStack() as stack:
            # The official driver loads and warms up while the first server starts (neither is timed);
            # every encode waits until the driver is idle, and runs alone.
            official = Official(
                python, reference, ckpt, tmp / "reference" / "images.npz", a.preset, a.seed, src, a.threads,
                tmp / "official.log",
            )  # fmt: skip
            stack.callback(official.close)
            for precision in a.head_precisions:  # started and encoded one after the other: no overlap
                t0 = time.monotonic()
                s = stack.enter_context(Fourrc(precision, env, tmp))
                servers.append(s)
                model = s.check_model()
                if official.info is None:
                    official.wait_ready()
                    print(
                        f"official: torch {official.info['torch']}, {official.info['threads']} threads, "
                        f"warm-up forward {official.info['warmup_s']:.2f} s",
                        flush=True,
                    )
                encode_watch = CpuWatch(
                    {
                        "bench": os.getpid(),
                        "official": official.proc.pid,
                        **{x.precision: x.server.proc.pid for x in servers},
                    }
                )
                encode_watch.start()
                doc = s.upload(video, frames)
                s.encode_others_cores = encode_watch.stop()
                print(
                    f"fourrc {precision}: server up and video encoded in {time.monotonic() - t0:.0f} s "
                    f"(model {model['preset']}, {model['hash'][:10]}); {doc['frame_count']} frames of "
                    f"{doc['image_size'][0]}x{doc['image_size'][1]}, patch grid {doc['patch_grid']}, "
                    f"encode {doc['encode_seconds']:.2f} s (other processes used {s.encode_others_cores:.2f} cores "
                    "meanwhile); frames identical to the official input",
                    flush=True,
                )
                s.query(src)  # warm-up: camera head, hot cache, ORT's first run at this shape
            watch = CpuWatch(
                {
                    "bench": os.getpid(),
                    "official": official.proc.pid,
                    **{x.precision: x.server.proc.pid for x in servers},
                }
            )
            sides = ["official", *a.head_precisions]
            diffs: dict[str, dict] = {}
            response_bytes: dict[str, int] = {}
            rounds: list[dict] = []
            max_rounds = max(a.repeats, a.max_rounds or 4 * a.repeats) if a.max_other_cores is not None else a.repeats
            while sum(r["kept"] for r in rounds) < a.repeats and len(rounds) < max_rounds:
                i = len(rounds)
                order = sides[i % len(sides) :] + sides[: i % len(sides)]
                this: dict = {
                    "order": order,
                    "load_average": os.getloadavg()[0],
                    "others_cores": {},
                    "idle_sides_cores": {},
                }
                for side in order:
                    watch.start()
                    if side == "official":
                        this["official"] = official.run()
                    else:
                        s = next(x for x in servers if x.precision == side)
                        seconds, r, m = s.query(src)
                        this[side] = {"seconds": seconds, "metrics": m}
                        if "server-timing" in r.headers:
                            this[side]["timing"] = parse_server_timing(r.headers["server-timing"])
                        response_bytes[side] = len(r.content)
                        if side not in diffs:
                            diffs[side] = diffs_vs_official(decode_results(r), ref, src)
                    this["others_cores"][side] = watch.stop()
                    # the bench's other sides, which should be idle meanwhile
                    this["idle_sides_cores"][side] = sum(v for k, v in watch.own.items() if k not in (side, "bench"))
                busiest = max(this["others_cores"].values(), default=0.0)
                this["kept"] = a.max_other_cores is None or busiest <= a.max_other_cores
                rounds.append(this)
                others = f", others used up to {busiest:.2f} cores" if busiest == busiest else ""
                idle = max(this["idle_sides_cores"].values(), default=0.0)
                others += f", idle sides up to {idle:.2f} cores" if idle > 0.05 else ""
                print(
                    f"round {i + 1} (load {this['load_average']:.2f}{others}"
                    f"{'' if this['kept'] else ': too busy, not kept'}): "
                    + ", ".join(f"{side} {this[side]['seconds']:.2f} s" for side in order),
                    flush=True,
                )

    kept = [r for r in rounds if r["kept"]]
    if len(kept) < a.repeats:  # --max-other-cores: never quiet enough; the least busy rounds instead
        least = sorted(range(len(rounds)), key=lambda k: max(rounds[k]["others_cores"].values()))[: a.repeats]
        kept = [rounds[k] for k in sorted(least)]
        print(
            f"warning: only {sum(r['kept'] for r in rounds)} of {len(rounds)} rounds were quiet "
            f"(<= {a.max_other_cores} cores of other processes); the {a.repeats} least busy ones are used"
        )
    off_runs = [r["official"] for r in kept]
    off_times = [o["seconds"] for o in off_runs]
    off_s = med(off_times)
    parts = {k: med([o["parts"][k] for o in off_runs]) for k in off_runs[0]["parts"]}
    result = {
        "machine": {
            "cores": os.cpu_count(),
            "load_average_start": list(load_start),
            "load_average_end": list(os.getloadavg()),
        },
        "config": {
            "reference": str(reference),
            "python": python,
            "preset": a.preset,
            "seed": a.seed,
            "frames": N,
            "height": H,
            "width": W,
            "patch_grid": [H // 14, W // 14],
            "source": src,
            "targets": N - 1,
            "repeats": a.repeats,
            "rounds_run": len(rounds),
            "max_other_cores": a.max_other_cores,
            "threads": a.threads,
            "official_torch": official.info["torch"],
            "official_threads": official.info["threads"],
        },
        "official": {
            "forward_s": off_s,
            "min_s": min(off_times),
            "runs_s": off_times,
            "warmup_s": official.info["warmup_s"],
            "parts_s": parts,
            "runs_parts_s": [o["parts"] for o in off_runs],
            # like for like with fourrc's heads: the motion decoder and track DPT per target frame
            "motion_per_target_s": (parts["motion_decoder"] + parts["track_head"]) / N,
            "geometry_per_frame_s": (parts["head"] + parts["cam_dec"]) / N,
        },
        "fourrc": {},
        "rounds": [
            {
                "kept": any(r is k for k in kept),
                "order": r["order"],
                "load_average": r["load_average"],
                "others_cores": r["others_cores"],
                "idle_sides_cores": r["idle_sides_cores"],
                **{side: r[side]["seconds"] for side in r["order"]},
            }
            for r in rounds
        ],
    }
    for p in a.head_precisions:
        runs = [r[p]["seconds"] for r in kept]
        q = med(runs)
        s = next(x for x in servers if x.precision == p)
        metrics = {k: med([r[p]["metrics"][k] for r in kept]) for k in kept[0][p]["metrics"]}
        timings = [r[p]["timing"] for r in kept if "timing" in r[p]]
        result["fourrc"][p] = {
            "query_s": q,
            "min_s": min(runs),
            "runs_s": runs,
            "ratio": q / off_s,
            "ratio_min": min(runs) / min(off_times),
            "ratio_per_round": [r[p]["seconds"] / r["official"]["seconds"] for r in kept],
            "encode_s": s.video["encode_seconds"],
            "encode_others_cores": s.encode_others_cores,
            "image_size": s.video["image_size"],
            "processed_size_matches": s.video["image_size"] == [H, W],
            "frames_identical": True,  # checked in Fourrc.upload, which fails otherwise
            "pairs": N - 1,
            "response_mb": response_bytes[p] / 1e6,
            "metrics_s": metrics,
            "motion_per_pair_s": metrics["motion_s"] / max(metrics["motion_items"], 1),
            "server_timing_ms": ({k: med([t.get(k, 0.0) for t in timings]) for k in timings[0]} if timings else None),
            "max_rel_diff_vs_official": diffs[p],
        }
    main_p = "fp32" if "fp32" in result["fourrc"] else a.head_precisions[0]
    result["official_forward_s"] = off_s
    result["fourrc_query_s"] = result["fourrc"][main_p]["query_s"]
    result["ratio"] = result["fourrc"][main_p]["ratio"]
    result["encode_s"] = result["fourrc"][main_p]["encode_s"]
    return result


def _list(values: list[float], fmt: str = ".2f") -> str:
    return ", ".join(f"{v:{fmt}}" for v in values)


def report(res: dict) -> None:
    c, o = res["config"], res["official"]
    print()
    print(
        f"## fourrc vs the official 4RC forward: preset {c['preset']} (seeded random weights), N = {c['frames']} "
        f"at {c['height']}x{c['width']} (patch grid {c['patch_grid'][0]}x{c['patch_grid'][1]}), source {c['source']} "
        f"-> {c['targets']} targets, {c['threads']} threads, median of {c['repeats']}, interleaved"
    )
    la, lb = res["machine"]["load_average_start"], res["machine"]["load_average_end"]
    kept = [r for r in res["rounds"] if r["kept"]]
    per_round = _list([r["load_average"] for r in kept])
    others = _list([max(r["others_cores"].values()) for r in kept])
    print(
        f"machine: {res['machine']['cores']} cores, load average {la[0]:.2f} at the start, {per_round} at the "
        f"rounds used, {lb[0]:.2f} at the end; other processes' CPU during the rounds used (max over each "
        f"round's calls): {others} cores ({c['rounds_run']} rounds run)"
    )
    print()
    print("| what | median s | min s | fourrc / official (medians) | (minima) | encode s (worker) |")
    print("|---|---:|---:|---:|---:|---:|")
    print(
        f"| official `Arc.forward` (encoder + all heads, fp32 torch) | {o['forward_s']:.2f} | {o['min_s']:.2f} | | | |"
    )
    for p, f in res["fourrc"].items():
        print(
            f"| fourrc, one `POST /query`, {p} heads | {f['query_s']:.2f} | {f['min_s']:.2f} | {f['ratio']:.2f}x | "
            f"{f['ratio_min']:.2f}x | {f['encode_s']:.2f} |"
        )
    ratio = res["ratio"]
    verdict = "met" if ratio <= TARGET_RATIO else "missed"
    print(f"\nissue 22 target (fp32 query <= {TARGET_RATIO}x the official forward, medians): {verdict} ({ratio:.2f}x)")
    spread = max(o["runs_s"]) / min(o["runs_s"])
    if spread > 1.3:
        print(
            f"warning: the official forward varied {spread:.1f}x between rounds (a busy machine: torch's thread pool "
            "suffers most from a busy core); the ratios are not reliable, rerun at a quiet moment or with more --repeats"
        )
    print(f"official runs: {_list(o['runs_s'])} s (warm-up {o['warmup_s']:.2f} s)")
    print("official split (s, median): " + ", ".join(f"{k} {v:.2f}" for k, v in o["parts_s"].items()))
    for p, f in res["fourrc"].items():
        m = f["metrics_s"]
        print(
            f"\nfourrc {p}: runs {_list(f['runs_s'])} s, per round / official {_list(f['ratio_per_round'])}; "
            f"response {f['response_mb']:.1f} MB"
        )
        heads = ", ".join(
            f"{h} {m[f'{h}_s']:.2f} s ({m[f'{h}_calls']:.0f} calls, {m[f'{h}_items']:.0f} items)" for h in HEADS
        )
        print(f"  /metrics (median per query): endpoint {m['endpoint_s']:.2f} s; heads: {heads}")
        if f["server_timing_ms"]:
            print(
                "  Server-Timing (ms, median): " + ", ".join(f"{k} {v:.0f}" for k, v in f["server_timing_ms"].items())
            )
        print(
            f"  motion per target: fourrc {f['motion_per_pair_s']:.3f} s, official {o['motion_per_target_s']:.3f} s "
            f"(motion decoder + track DPT / N)"
        )
        d = f["max_rel_diff_vs_official"]
        print("  max relative difference vs the official outputs: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reference", required=True, type=Path, help="checkout of the official code with reference_4rc.py")
    ap.add_argument("--python", help="the reference venv's python (default $FOURRC_4RC_REFERENCE_PYTHON)")
    ap.add_argument("--preset", default="small", help="reference_4rc.py preset (small: ViT-S width)")
    ap.add_argument("--frames", type=int, default=8, help="N frames")
    ap.add_argument("--height", type=int, default=196)
    ap.add_argument("--width", type=int, default=252)
    ap.add_argument("--source", type=int, default=0, help="source / query frame")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2, help="torch threads (official), ORT and torch threads (fourrc)")
    ap.add_argument(
        "--max-other-cores",
        type=float,
        help="keep only rounds in which other processes used at most this many cores during every timed call "
        "(a shared machine); busier rounds are run again, up to --max-rounds (default: keep every round)",
    )
    ap.add_argument("--max-rounds", type=int, help="with --max-other-cores: most rounds run (default 4 x --repeats)")
    ap.add_argument("--head-precisions", nargs="+", default=["fp32", "int8"], choices=("fp32", "int8"))
    ap.add_argument(
        "--cache",
        type=Path,
        default=ROOT / ".cache" / "bench-vs-official",
        help="kept between runs: the seeded checkpoint and the server's ONNX heads exported from it",
    )
    ap.add_argument("--json", type=Path, help="also write the results here")
    a = ap.parse_args(argv)
    if not (a.reference / "reference_4rc.py").is_file():
        raise SystemExit(f"{a.reference}: no reference_4rc.py (the official code's harness)")
    if a.repeats < 1:
        raise SystemExit("--repeats must be >= 1")
    res = run(a)
    report(res)
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
