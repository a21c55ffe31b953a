"""Throughput of the synthetic scene generator (``fourrc.synth``).

    python bench/synth.py [--clips 6] [--frames 24] [--workers 2]

Prints, per resolution, the measured render time per frame and per clip in one process, the
clips/hour that gives per core and with ``--workers`` processes in parallel, and the cost of the
dense ground-truth queries (positions to all frames, visibility).  All figures are measured in
this run; nothing is assumed.  On a shared machine compare the CPU-time figure (ms/frame of
process CPU), which other processes' load disturbs less than wall time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one BLAS thread per process: workers scale by process
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

from fourrc.synth import generate_scene

RESOLUTIONS = ((128, 160), (256, 320))


def _one(args: tuple[int, int, int, int]) -> tuple[float, float]:
    """Render one clip; (wall seconds, CPU seconds of this process)."""
    seed, frames, h, w = args
    t0, c0 = time.perf_counter(), time.process_time()
    generate_scene(seed, frames, h, w)
    return time.perf_counter() - t0, time.process_time() - c0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clips", type=int, default=6, help="clips per measurement")
    ap.add_argument("--frames", type=int, default=24)
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    print(
        f"fourrc.synth: {a.frames}-frame clips, {a.clips} clips per measurement, cpu_count={os.cpu_count()}, "
        f"load average before: {os.getloadavg()[0]:.2f}"
    )
    generate_scene(0, 2, 32, 32)  # warm-up (imports, caches)
    for h, w in RESOLUTIONS:
        jobs = [(1000 + i, a.frames, h, w) for i in range(a.clips)]
        serial = [_one(j) for j in jobs]
        per_clip = sum(x[0] for x in serial) / len(serial)
        cpu_clip = sum(x[1] for x in serial) / len(serial)
        t0 = time.perf_counter()
        with ProcessPoolExecutor(a.workers) as pool:
            list(pool.map(_one, jobs * a.workers))
        par_wall = time.perf_counter() - t0
        par_rate = len(jobs) * a.workers / par_wall * 3600
        scene = generate_scene(1000, a.frames, h, w)
        t0 = time.perf_counter()
        scene.positions_multi(a.frames // 2, range(a.frames))
        t_pos = time.perf_counter() - t0
        t0 = time.perf_counter()
        scene.visibility_multi(a.frames // 2, range(a.frames))
        t_vis = time.perf_counter() - t0
        print(
            f"{h}x{w}: {1000 * per_clip / a.frames:6.1f} ms/frame ({1000 * cpu_clip / a.frames:.1f} CPU), "
            f"{per_clip:5.2f} s/clip, "
            f"{3600 / per_clip:7.0f} clips/h on 1 process; {par_rate:7.0f} clips/h with {a.workers} processes "
            f"(incl. pool start-up) | dense GT from the middle frame to all {a.frames} frames: "
            f"positions {1000 * t_pos:.0f} ms, visibility {1000 * t_vis:.0f} ms"
        )


if __name__ == "__main__":
    main()
