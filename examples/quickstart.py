"""Quickstart: upload a video, wait for its encode, then write the first frame's point cloud and
the 3D tracks of a grid of its pixels as PLY files (open them in MeshLab, CloudCompare, Blender).

    python examples/quickstart.py VIDEO [--url http://127.0.0.1:8000] [--out out/]

Needs only the SDK (``pip install fourrc``) and a running server (``fourrc serve``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from fourrc.client import Client, pixel_grid


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("video", type=Path, help="a video file (mp4, mov, ...)")
    parser.add_argument("--url", default=None, help="server URL (default: $FOURRC_BASE_URL or http://127.0.0.1:8000)")
    parser.add_argument("--out", type=Path, default=Path("."), help="folder for the PLY files")
    parser.add_argument("--max-frames", type=int, default=16, help="frames sampled from the video")
    parser.add_argument("--resolution", type=int, default=None, help="processed long side (default: the model's)")
    parser.add_argument("--grid", type=int, default=16, help="track a grid x grid of pixels of frame 0")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    with Client(args.url) as client:
        video = client.upload(
            args.video,
            max_frames=args.max_frames,
            resolution=args.resolution,
            on_progress=lambda sent, total: print(f"\rupload {sent}/{total} bytes", end=""),
        )
        print(f"\nvideo {video.id}: {video.status}")
        video.wait(on_progress=lambda v: print(f"\r{v.stage:>10} {v.progress:6.1%}", end=""))
        print(
            f"\nready: {video.frame_count} frames of {video.image_size[1]}x{video.image_size[0]} "
            f"(model {video.model.preset}{'' if video.model.trained else ', UNTRAINED'})"
        )

        cloud = video.points(0).to_ply(args.out / "frame0_points.ply")
        print(f"wrote {cloud}: the world points of frame 0")

        grid = pixel_grid(video.image_size, args.grid)
        tracks = video.tracks(0, grid)  # every frame by default
        path = tracks.to_ply(args.out / "frame0_tracks.ply")
        print(f"wrote {path}: {tracks.tracks.shape[1]} pixel tracks over {tracks.tracks.shape[0]} frames")


if __name__ == "__main__":
    main()
