"""``fourrc predict``: run the model offline on a video or on images and write an ``.npz``.

    fourrc predict clip.mp4 --resolution 504 --out result.npz [--motion-source 0]
    fourrc predict a.png b.png c.png --fps 10 --checkpoint weights/fourrc-tiny --out result.npz

INPUT is one video file (every frame decoded with OpenCV, timestamps from the container,
``CAP_PROP_POS_MSEC``; ``--stride`` / ``--max-frames`` to subsample) or image files (one frame
each, timestamps index / ``--fps``, default 1 fps).  Without ``--checkpoint`` the default model is
used (``$FOURRC_CHECKPOINT``, the shipped ``weights/fourrc-tiny``, or an UNTRAINED random tiny
model with a warning).

Output keys
-----------
S frames, processed size H x W (long side = ``--resolution``, sides multiples of 14, by the
checkpoint's own pre-processing: ``fourrc.model.preprocess.spec_for``), patch grid h = H/14,
w = W/14.  Float arrays are float32.

- ``depth`` (S, H, W): planar z-depth, relative scale.
- ``depth_conf`` (S, H, W): depth confidence (>= 1, higher is more confident).
- ``rays`` (S, 8h, 8w, 6): ray map, channels 0-2 world ray direction, 3-5 ray origin (camera centre).
- ``ray_conf`` (S, 8h, 8w): ray confidence (>= 1).
- ``extrinsics`` (S, 3, 4): world-to-camera [R | t], OpenCV axes (x right, y down, z forward);
  the world frame is frame 0's camera (the paper's; ``extrinsics[0]`` is [I | 0]).
- ``intrinsics`` (S, 3, 3): pinhole K in pixels of the processed H x W image.
- ``points`` (S, H, W, 3): world point map (depth unprojected with the cameras above).
- ``timestamps`` (S,) float64: seconds of each frame.
- ``frame_indices`` (S,) int64: index of each frame in the input (decoded video frames or image order).
- ``reference_view`` () int64: the frame DA3's reference-view selection made the encoder's
  reference (0 for < 3 frames); the outputs are re-expressed in frame 0's camera regardless.
- ``images`` (S, H, W, 3) uint8: the processed RGB frames the outputs are aligned with.
- ``preprocessing`` () str: JSON of the pre-processing used (``PreprocessSpec``: name, resize,
  normalization, resolution, max_frames).
- with ``--motion-source I`` also ``motion`` (S, H, W, 3): world displacement ΔP of frame I's
  points from its time to each frame's time (zero for frame I itself), and ``motion_conf`` (S, H, W).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .preprocess import PATCH
from .presets import PRESETS

# The largest --resolution: 4x the position-embedding grid (518 px = 37 patches for every preset),
# which is interpolated beyond it.  Above that the model is far from anything it saw, and a
# mistyped value (--resolution 100000) would otherwise run the machine out of memory.
MAX_RESOLUTION = 4 * max(p.img_size for p in PRESETS.values())

VIDEO_EXTENSIONS = {".mp4", ".mov", ".avi", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg", ".wmv", ".flv", ".3gp"}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("inputs", nargs="+", metavar="INPUT", help="one video file, or image files")
    parser.add_argument(
        "--checkpoint",
        help="checkpoint directory (fourrc, released 4RC or DA3 layout) or hf:OWNER/NAME; default: the default model",
    )
    parser.add_argument(
        "--resolution",
        type=int,
        default=None,
        help="long side in pixels (default: the checkpoint's: 512 for the released 4RC, else its "
        "training resolution, else 504)",
    )
    parser.add_argument("--out", required=True, help="output .npz path")
    parser.add_argument(
        "--motion-source", type=int, default=None, metavar="I", help="also write motion from frame I to every frame"
    )
    parser.add_argument("--max-frames", type=int, default=None, help="video: keep at most this many frames")
    parser.add_argument("--stride", type=int, default=1, help="video: keep every k-th frame")
    parser.add_argument("--fps", type=float, default=1.0, help="images: frame rate for their timestamps (default 1)")
    parser.add_argument(
        "--use-ray-pose", action="store_true", help="cameras from the ray map (RANSAC) instead of the camera decoder"
    )
    parser.add_argument(
        "--ref-view-strategy",
        default=None,
        choices=["saddle_balanced", "saddle_sim_range", "first", "middle"],
        help="the encoder's reference view (default: the model's: first for the released 4RC)",
    )
    parser.add_argument("--device", default=None, help="torch device (default: cuda if available, else cpu)")


def decode_video(
    path: str | Path, stride: int = 1, max_frames: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every ``stride``-th frame of a video (at most ``max_frames``) -> (frames (S, H, W, 3) uint8
    RGB, timestamps (S,) float64 seconds, frame indices (S,) int64)."""
    import cv2

    if stride < 1:
        raise ValueError("--stride must be >= 1")
    cap = cv2.VideoCapture(str(path))
    if not cap.isOpened():
        raise ValueError(f"{path}: OpenCV cannot open this video")
    frames, stamps, indices = [], [], []
    i = 0
    try:
        while max_frames is None or len(frames) < max_frames:
            if i % stride:
                if not cap.grab():
                    break
            else:
                ok, frame = cap.read()
                if not ok or frame is None:
                    break
                # After a read, POS_MSEC is the presentation time of the frame just decoded.
                stamps.append(cap.get(cv2.CAP_PROP_POS_MSEC) / 1000.0)
                frames.append(cv2.cvtColor(frame, cv2.COLOR_BGR2RGB))
                indices.append(i)
            i += 1
        fps = cap.get(cv2.CAP_PROP_FPS)
    finally:
        cap.release()
    if not frames:
        raise ValueError(f"{path}: no decodable video frame")
    ts = np.asarray(stamps, dtype=np.float64)
    idx = np.asarray(indices, dtype=np.int64)
    if ts.size > 1 and not np.all(np.diff(ts) > 0):
        # Containers without usable timestamps: fall back to the nominal frame rate.
        fps = fps if fps and np.isfinite(fps) and fps > 0 else 30.0
        ts = idx / fps
    return np.stack(frames), ts, idx


def read_images(paths: list[str]) -> list[np.ndarray]:
    import cv2

    out = []
    for p in paths:
        img = cv2.imread(str(p), cv2.IMREAD_COLOR)
        if img is None:
            raise ValueError(f"{p}: not an image OpenCV can read")
        out.append(cv2.cvtColor(img, cv2.COLOR_BGR2RGB))
    return out


def preprocess_list(frames: list[np.ndarray] | np.ndarray, resolution: int, resize: str = "round") -> np.ndarray:
    """Resize each frame (``preprocess.resize_frame``); frames of different sizes are centre-cropped
    to the smallest processed size, as DA3's input processor does.  -> uint8 (S, H, W, 3)."""
    from .preprocess import resize_frame

    resized = [resize_frame(np.ascontiguousarray(f), resolution, resize) for f in frames]
    H = min(r.shape[0] for r in resized)
    W = min(r.shape[1] for r in resized)
    out = []
    for r in resized:
        top, left = (r.shape[0] - H) // 2, (r.shape[1] - W) // 2
        out.append(r[top : top + H, left : left + W])
    return np.stack(out)


def load_inputs(args) -> tuple[list[np.ndarray] | np.ndarray, np.ndarray, np.ndarray]:
    paths = [Path(p) for p in args.inputs]
    for p in paths:
        if not p.is_file():
            raise ValueError(f"{p}: no such file")
    videos = [p for p in paths if p.suffix.lower() in VIDEO_EXTENSIONS]
    if videos:
        if len(paths) != 1:
            raise ValueError("give one video, or image files (not both, not several videos)")
        return decode_video(paths[0], args.stride, args.max_frames)
    if not args.fps > 0:
        raise ValueError("--fps must be positive")
    frames = read_images([str(p) for p in paths])
    idx = np.arange(len(frames), dtype=np.int64)
    return frames, idx / float(args.fps), idx


def predict(
    model,
    frames,
    timestamps,
    frame_indices,
    resolution: int | None = None,
    motion_source: int | None = None,
    use_ray_pose: bool = False,
    ref_view_strategy: str | None = None,
) -> dict[str, np.ndarray]:
    """Run ``model`` on uint8 RGB frames -> the arrays of the npz (see the module docstring).
    ``resolution`` None: the checkpoint's default."""
    import json
    from dataclasses import replace

    import torch

    from .preprocess import normalize, spec_for

    spec = spec_for(model.config)
    spec = replace(spec, resolution=resolution or spec.resolution)
    images = preprocess_list(frames, spec.resolution, spec.resize)
    x = torch.from_numpy(normalize(images, spec.normalization))
    out = model(
        x,
        torch.as_tensor(timestamps, dtype=torch.float64),
        motion_source=motion_source,
        use_ray_pose=use_ray_pose,
        ref_view_strategy=ref_view_strategy,
    )
    result = {k: v.detach().float().cpu().numpy() for k, v in out.items() if k != "reference_view"}
    result["reference_view"] = np.asarray(int(out["reference_view"]), dtype=np.int64)
    result["timestamps"] = np.asarray(timestamps, dtype=np.float64)
    result["frame_indices"] = np.asarray(frame_indices, dtype=np.int64)
    result["images"] = images
    result["preprocessing"] = np.asarray(json.dumps(spec.to_dict(), sort_keys=True))
    return result


def run(args: argparse.Namespace) -> int:
    import torch

    from .checkpoint import load_checkpoint
    from .default import load_default_model
    from .fourrc import MotionUnavailableError

    if args.resolution is not None and args.resolution < 2 * PATCH:
        raise ValueError(f"--resolution {args.resolution} is below {2 * PATCH} (two patches; the server's minimum)")
    if args.resolution is not None and args.resolution > MAX_RESOLUTION:
        raise ValueError(
            f"--resolution {args.resolution} is above {MAX_RESOLUTION} (4x the position-embedding "
            "grid every preset is built with; memory grows with its square)"
        )
    device = args.device or ("cuda" if torch.cuda.is_available() else "cpu")
    try:
        torch.device(device)
    except RuntimeError as exc:  # a user's mistake, not ours: fourrc's CLI prints it as one line
        raise ValueError(f"--device {device!r}: {exc}") from None
    out = Path(args.out)
    if out.suffix != ".npz":  # np.savez would add it: name the file it writes
        out = out.with_name(out.name + ".npz")
    frames, ts, idx = load_inputs(args)  # a ValueError (no such file, ...): a one-line CLI error
    model, info = (
        load_checkpoint(args.checkpoint, device=device) if args.checkpoint else load_default_model(device=device)
    )
    resolution = args.resolution
    S = len(frames)
    if args.motion_source is not None and not 0 <= args.motion_source < S:
        raise ValueError(f"--motion-source {args.motion_source} is not a frame index (0..{S - 1})")
    try:
        result = predict(
            model, frames, ts, idx, resolution, args.motion_source, args.use_ray_pose, args.ref_view_strategy
        )
    except MotionUnavailableError as exc:
        raise ValueError(str(exc)) from exc
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(out, **result)
    H, W = result["depth"].shape[1:]
    print(
        f"{out}: {S} frames at {H}x{W}, reference view {int(result['reference_view'])}, "
        f"model {info.preset} ({info.format}{'' if info.trained else ', UNTRAINED'})"
    )
    return 0
