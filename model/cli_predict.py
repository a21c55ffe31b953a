"""``fourrc predict``: run the model offline on a video or on images and write an ``.npz``.

    fourrc predict clip.mp4 --resolution 504 --out result.npz [--motion-source 0]
    fourrc predict a.png b.png c.png --fps 10 --checkpoint weights/fourrc-tiny --out result.npz

INPUT is one video file or image files.  A video is sampled and decoded by the server's own code
(``fourrc.server.ingest.decode``): ``--max-frames``, ``--stride``, ``--fps``, ``--start`` and
``--end`` mean what they mean in ``POST /videos`` (by default the model's frame count, 30 for the
released 4RC and 32 otherwise, spread evenly by timestamp; timestamps are the container's).
Image files are one frame each, in order, with timestamps index / ``--fps`` (default 1 fps).
Without ``--checkpoint`` the default model is used (``$FOURRC_CHECKPOINT``, the shipped
``weights/fourrc-tiny``, or an UNTRAINED random tiny model with a warning).

The stages (loading the model, decoding, encoding, writing) are printed on stderr with the seconds
elapsed, and the encoder's blocks drive a progress bar.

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
import sys
import time
from contextlib import contextmanager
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
    parser.add_argument(
        "--max-frames",
        type=int,
        default=None,
        help="video: frames to sample (default: the model's, 30 for the released 4RC, else 32)",
    )
    parser.add_argument("--stride", type=int, default=None, help="video: every k-th decoded frame instead")
    parser.add_argument(
        "--fps",
        type=float,
        default=None,
        help="video: sample at this rate, by real timestamps; images: their frame rate (default 1)",
    )
    parser.add_argument("--start", type=float, default=None, help="video: first second to sample")
    parser.add_argument("--end", type=float, default=None, help="video: last second to sample")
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


def video_sampling(args, default_count: int):
    """The server's ``Sampling`` of ``POST /videos`` from the command's options."""
    from fourrc.server.errors import APIError
    from fourrc.server.ingest.decode import Sampling

    try:
        return Sampling(
            max_frames=args.max_frames or default_count,
            stride=args.stride,
            fps=args.fps,
            start=args.start or 0.0,
            end=args.end,
        )
    except APIError as exc:  # the server's 422 text, as a one-line CLI error
        raise ValueError(exc.message) from None


def decode_video(path: str | Path, sampling) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The frames of a video that ``sampling`` (the server's ``Sampling``) picks, decoded by the
    server's ``decode`` -> (frames (S, H, W, 3) uint8 RGB, timestamps (S,) float64 seconds, frame
    indices (S,) int64 among all decoded frames)."""
    from fourrc.server.errors import APIError
    from fourrc.server.ingest.decode import decode

    try:
        video = decode(Path(path), sampling)
    except APIError as exc:
        raise ValueError(f"{path}: {exc.message}") from None
    return video.frames, video.timestamps, video.source_indices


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


def input_video(args) -> Path | None:
    """The video among the inputs (None: image files); checks the inputs exist and mix not."""
    paths = [Path(p) for p in args.inputs]
    for p in paths:
        if not p.is_file():
            raise ValueError(f"{p}: no such file")
    videos = [p for p in paths if p.suffix.lower() in VIDEO_EXTENSIONS]
    if videos and len(paths) != 1:
        raise ValueError("give one video, or image files (not both, not several videos)")
    if not videos:
        given = [f"--{n.replace('_', '-')}" for n in ("max_frames", "stride", "start", "end") if getattr(args, n)]
        if given:
            raise ValueError(f"{', '.join(given)}: for a video only (image files are each one frame)")
    return videos[0] if videos else None


def load_inputs(args, default_count: int) -> tuple[list[np.ndarray] | np.ndarray, np.ndarray, np.ndarray]:
    video = input_video(args)
    if video is not None:
        return decode_video(video, video_sampling(args, default_count))
    fps = 1.0 if args.fps is None else args.fps
    if not fps > 0:
        raise ValueError("--fps must be positive")
    frames = read_images(list(args.inputs))
    idx = np.arange(len(frames), dtype=np.int64)
    return frames, idx / float(fps), idx


class Stages:
    """The command's stages on stderr, each with the seconds elapsed since the start."""

    def __init__(self, stream=None):
        self.stream = stream or sys.stderr
        self.t0 = time.perf_counter()

    def __call__(self, message: str) -> None:
        self.stream.write(f"[{time.perf_counter() - self.t0:6.1f} s] {message}\n")
        self.stream.flush()


@contextmanager
def block_progress(model, bar):
    """Advance ``bar`` as each of the encoder's blocks finishes (forward hooks, removed after)."""
    blocks = list(getattr(getattr(model, "encoder", None), "blocks", []))
    done = [0]

    def advance(*_):
        done[0] += 1
        bar.show(min(done[0] / len(blocks), 1.0), f"encoder block {min(done[0], len(blocks))}/{len(blocks)}")

    handles = [b.register_forward_hook(advance) for b in blocks]
    try:
        yield
    finally:
        for h in handles:
            h.remove()
        bar.done()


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

    from fourrc.client.cli_shell import ProgressBar

    from .checkpoint import load_checkpoint
    from .default import load_default_model
    from .fourrc import MotionUnavailableError
    from .preprocess import default_max_frames, spec_for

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
    video = input_video(args)  # a ValueError (no such file, ...): a one-line CLI error, before the model loads
    stage = Stages()
    stage(f"loading the model ({args.checkpoint or 'default'}) on {device}")
    model, info = (
        load_checkpoint(args.checkpoint, device=device) if args.checkpoint else load_default_model(device=device)
    )
    spec = spec_for(model.config)
    stage(f"model {info.preset} ({info.format}); decoding {video or f'{len(args.inputs)} images'}")
    frames, ts, idx = load_inputs(args, default_max_frames(spec))
    resolution = args.resolution
    S = len(frames)
    if args.motion_source is not None and not 0 <= args.motion_source < S:
        raise ValueError(f"--motion-source {args.motion_source} is not a frame index (0..{S - 1})")
    stage(f"{S} frames; encoding at resolution {resolution or spec.resolution}, then the heads")
    try:
        with block_progress(model, ProgressBar()):
            result = predict(
                model, frames, ts, idx, resolution, args.motion_source, args.use_ray_pose, args.ref_view_strategy
            )
    except MotionUnavailableError as exc:
        raise ValueError(str(exc)) from exc
    stage(f"writing {out}")
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(out, **result)
    stage("done")
    H, W = result["depth"].shape[1:]
    print(
        f"{out}: {S} frames at {H}x{W}, reference view {int(result['reference_view'])}, "
        f"model {info.preset} ({info.format}{'' if info.trained else ', UNTRAINED'})"
    )
    return 0
