"""Batch motion queries: one ``POST /query`` asks where the pixels of a source frame are at every
other frame's time (and at a few in-between times), answered with batched head calls.

    python examples/batch_motion.py VIDEO [--url http://127.0.0.1:8000] [--source 0]

Prints, per target, the mean and largest 3D displacement of the source frame's points, and writes
P_source(t_last) as PLY.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from fourrc.client import Client


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("video", type=Path, help="a video file")
    parser.add_argument("--url", default=None, help="server URL (default: $FOURRC_BASE_URL or http://127.0.0.1:8000)")
    parser.add_argument("--source", type=int, default=0, help="source frame index")
    parser.add_argument("--max-frames", type=int, default=16)
    parser.add_argument("--resolution", type=int, default=None)
    parser.add_argument("--out", type=Path, default=Path("."))
    args = parser.parse_args()

    with Client(args.url) as client:
        video = client.upload(args.video, max_frames=args.max_frames, resolution=args.resolution).wait()
        ts = video.timestamps
        pairs: list = [(args.source, t) for t in range(video.frame_count)]
        # times between frames are snapped to the nearest encoded frame by the server
        pairs += [{"source": args.source, "target_time": (a + b) / 2} for a, b in zip(ts[:-1:4], ts[1::4])]
        results = video.query(pairs, fields=["motion", "motion_conf", "points_target"])

        print(f"source frame {args.source} (t = {ts[args.source]:.3f} s), {len(results)} targets")
        print(" target   time(s)  asked(s)   mean|dP|    max|dP|  mean conf")
        for r in results:
            d = np.linalg.norm(r.motion, axis=-1)
            d = d[np.isfinite(d)]
            asked = "" if r.requested_time is None else f"{r.requested_time:8.3f}"
            print(
                f"{r.target:7d} {r.target_time:9.3f} {asked:>9} {d.mean():10.4f} {d.max():10.4f} "
                f"{np.nanmean(r.motion_conf):10.3f}"
            )

        last = max(results[: video.frame_count], key=lambda r: r.target_time)
        args.out.mkdir(parents=True, exist_ok=True)
        path = last.point_map().to_ply(args.out / f"frame{args.source}_at_{last.target}.ply")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
