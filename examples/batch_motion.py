"""Batch motion queries: one ``POST /query`` asks where the pixels of a source frame are at every
other frame's time (and at a few in-between times), answered with batched head calls.

    python examples/batch_motion.py VIDEO [--url http://127.0.0.1:8000] [--source 0]

Prints one row per frame: the mean and largest 3D displacement of the source frame's points at
that frame's time, and which in-between times were snapped to that frame (the server answers a
``target_time`` at the nearest encoded frame).  Writes P_source(t_last) as PLY.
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
        per_frame, between = results[: video.frame_count], results[video.frame_count :]
        # an in-between time is answered at the frame it snaps to: the same motion as that frame's
        # row, so it is named on that row instead of printed as a motion of its own
        snapped: dict[int, list[float]] = {}
        for r in between:
            snapped.setdefault(r.target, []).append(r.requested_time)

        print(f"source frame {args.source} (t = {ts[args.source]:.3f} s), {video.frame_count} frames")
        print(" target   time(s)   mean|dP|    max|dP|  mean conf  in-between times snapped here (s)")
        for r in per_frame:
            d = np.linalg.norm(r.motion, axis=-1)
            d = d[np.isfinite(d)]
            asked = ", ".join(f"{t:.3f}" for t in snapped.get(r.target, []))
            print(
                f"{r.target:7d} {r.target_time:9.3f} {d.mean():10.4f} {d.max():10.4f} "
                f"{np.nanmean(r.motion_conf):10.3f}  {asked}".rstrip()
            )

        last = max(per_frame, key=lambda r: r.target_time)
        args.out.mkdir(parents=True, exist_ok=True)
        path = last.point_map().to_ply(args.out / f"frame{args.source}_at_{last.target}.ply")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
