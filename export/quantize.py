"""int8 heads for the CPU: ``fourrc heads --int8`` and ``ensure_export(..., int8=True)``.

What each head gets (chosen by measurement, ``bench/heads.py``; see docs/performance.md):

- geometry: static QDQ int8 on its Conv layers (the DualDPT is almost all convs): weights int8
  per output channel (symmetric), activations uint8 with ranges calibrated (MinMax) on the
  model's own latents.  ONNX Runtime fuses each DequantizeLinear-Conv-QuantizeLinear into an
  integer conv.
- geometry_scaled: the same, calibrated on the same latents at both scales it serves (1/2 and
  1/4: its last convs see maps resampled to those sizes).
- motion: dynamic int8 on the MatMuls of the transformer decoder's linears: weights int8,
  activations quantised per call from their own range, so no range can be wrong for a scene
  unlike the calibration one.  The attention products (activation by activation) stay fp32:
  quantising them as well measured no faster.  Its DPT convs get the geometry head's static
  QDQ int8, calibrated on motion pairs of the same latents, except the full-resolution output
  convs after the last upsampling: ΔP is small beside the scene (a static uint8 range there
  rounds a shipped model's ΔP of ~1e-4 scene scales to zero), so those stay fp32.
- camera: fp32 (a few small Gemms on one token per frame: nothing to gain).

Calibration latents are the model's own: a synthetic scene (``fourrc.synth``) rendered at the
model's serving resolution, pre-processed and encoded as the encode worker does, and stored
through the server's latent dtype (fp16) and read back, so the heads are calibrated on exactly the
values they will be fed.  The export measures its error against the fp32 heads on a second,
held-out scene and records it in the manifest (``quantization.error_vs_fp32``).
"""

from __future__ import annotations

import logging
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .manifest import HEAD_NAMES, SCALED_DIVISORS, check_export, file_digest, read_manifest, write_manifest

log = logging.getLogger("fourrc.export")

CALIBRATION_SEED = 0  # synthetic scene of the calibration latents
CHECK_SEED = 1  # held-out synthetic scene of the error measured at export
SCENE_FRAMES = 8
# Error bounds against fp32 (median over pixels): depth relative error, and ΔP error as a
# fraction of the scene scale (median distance of the fp32 points from the reference camera).
DEPTH_BOUND = 0.01
MOTION_BOUND = 0.01

METHODS = {
    "geometry": "static QDQ int8 on Conv: weights int8 per channel (symmetric), activations uint8 "
    "calibrated (MinMax) on the model's own latents",
    "geometry_scaled": "static QDQ int8 on Conv: weights int8 per channel (symmetric), activations uint8 "
    "calibrated (MinMax) on the model's own latents at scales 1/2 and 1/4",
    "motion": "dynamic int8 on MatMul: weights int8, activations quantised per call; static QDQ int8 on Conv "
    "(as geometry, calibrated on motion pairs) except the output convs after the last Resize, which stay fp32",
    "camera": "fp32",
}


# --------------------------------------------------------------------------------------------
# The model's own latents, as the server stores them
# --------------------------------------------------------------------------------------------


def serving_resolution(model: Any) -> int:
    """The long side the server encodes uploads at by default for this model."""
    from fourrc.model.preprocess import default_resolution

    return int(default_resolution(model.config))


def encode_frames(model: Any, rgb: np.ndarray, timestamps: np.ndarray, dtype: str = "float16") -> list:
    """``FrameLatent`` records of uint8 RGB frames (S, H, W, 3) already at the processed size,
    encoded as the encode worker does and passed through ``dtype`` storage (to_bytes/from_bytes)."""
    import torch

    from fourrc.model.latent import FrameLatent
    from fourrc.model.preprocess import normalize, spec_for

    spec = spec_for(model.config)
    with torch.inference_mode():
        images = torch.from_numpy(normalize(rgb, spec.normalization))
        latent = model.eval().encode(images, torch.as_tensor(np.asarray(timestamps, np.float32)))
    return [FrameLatent.from_bytes(r.to_bytes(dtype=dtype)) for r in latent.split()]


def scene_latents(model: Any, seed: int, frames: int = SCENE_FRAMES, resolution: int | None = None) -> list:
    """The model's latents of synthetic scene ``seed`` (4:3, long side ``resolution``)."""
    from fourrc.model.preprocess import processed_size, spec_for
    from fourrc.synth import generate_scene

    r = resolution or serving_resolution(model)
    H, W = processed_size(3 * r, 4 * r, r, spec_for(model.config).resize)
    scene = generate_scene(seed, frames, H, W)
    return encode_frames(model, scene.rgb, scene.times)


def video_latents(model: Any, path: str | Path, frames: int = SCENE_FRAMES, resolution: int | None = None) -> list:
    """The model's latents of ``frames`` frames sampled evenly from a video file."""
    import cv2

    from fourrc.model.preprocess import resize_frame, spec_for

    r = resolution or serving_resolution(model)
    cap = cv2.VideoCapture(str(path))
    rgb, stamps = [], []
    ok, frame = cap.read()
    while ok:
        rgb.append(frame[..., ::-1])
        stamps.append(cap.get(cv2.CAP_PROP_POS_MSEC) / 1000.0)
        ok, frame = cap.read()
    cap.release()
    if not rgb:
        raise ValueError(f"{path}: no frames decoded")
    pick = np.linspace(0, len(rgb) - 1, min(frames, len(rgb))).round().astype(int)
    resize = spec_for(model.config).resize
    sampled = np.stack([resize_frame(np.ascontiguousarray(rgb[i]), r, resize) for i in pick])
    return encode_frames(model, sampled, np.asarray(stamps)[pick])


def head_feeds(frames: Sequence) -> dict[str, list[dict[str, np.ndarray]]]:
    """Batch-1 feeds of each head from ``FrameLatent`` records: one geometry call per frame, one
    scaled geometry call per frame and divisor, and motion pairs (source i, target i + 1 and
    i + S/2, mod S), as queries ask them."""
    from .runtime import output_grid

    S = len(frames)
    geometry = [
        {
            "patch_tokens": f.patch_tokens[None].astype(np.float32),
            "camera_token": f.camera_token[None].astype(np.float32),
        }
        for f in frames
    ]
    scaled = [
        {**g, "output_grid": output_grid(1, *g["patch_tokens"].shape[2:4], k)}
        for k in SCALED_DIVISORS
        for g in geometry
    ]
    motion = []
    if frames[0].time_token is not None and S > 1:
        for i in range(S):
            for j in sorted({(i + 1) % S, (i + S // 2) % S} - {i}):
                motion.append(
                    {
                        "source_tokens": frames[i].patch_tokens[None].astype(np.float32),
                        "target_tokens": frames[j].patch_tokens[None].astype(np.float32),
                        "target_time_token": frames[j].time_token[None].astype(np.float32),
                    }
                )
    return {"geometry": geometry, "geometry_scaled": scaled, "motion": motion}


# --------------------------------------------------------------------------------------------
# Quantisation
# --------------------------------------------------------------------------------------------


class _Feeds:
    """``onnxruntime.quantization.CalibrationDataReader`` over a list of feeds."""

    def __init__(self, feeds: list[dict[str, np.ndarray]]):
        self._it: Iterator = iter(feeds)

    def get_next(self):
        return next(self._it, None)


def quantize_convs(
    src: Path, dst: Path, calibration: list[dict[str, np.ndarray]], keep_fp32: Sequence[str] = ()
) -> None:
    """Static QDQ int8 on the Conv layers of ``src`` but the nodes named in ``keep_fp32``."""
    from onnxruntime.quantization import CalibrationMethod, QuantFormat, QuantType, quantize_static

    with tempfile.TemporaryDirectory() as tmp:  # the calibrator writes augmented models beside it
        quantize_static(
            str(src),
            str(dst),
            _Feeds(calibration),
            quant_format=QuantFormat.QDQ,
            op_types_to_quantize=["Conv"],
            nodes_to_exclude=list(keep_fp32),
            per_channel=True,
            activation_type=QuantType.QUInt8,
            weight_type=QuantType.QInt8,
            calibrate_method=CalibrationMethod.MinMax,
            extra_options={"CalibTensorRangeSymmetric": False, "WeightSymmetric": True},
            calibration_cache_path=Path(tmp) / "calibration",
        )


def output_convs(model_path: Path) -> list[str]:
    """Names of the Conv nodes after the graph's last Resize (in the exported, topologically
    sorted order): a DPT's full-resolution output convs."""
    import onnx

    nodes = onnx.load(str(model_path), load_external_data=False).graph.node
    last = max((i for i, n in enumerate(nodes) if n.op_type == "Resize"), default=-1)
    return [n.name for n in nodes[last + 1 :] if n.op_type == "Conv"]


def quantize_motion(src: Path, dst: Path, calibration: list[dict[str, np.ndarray]]) -> None:
    from onnxruntime.quantization import QuantType, quantize_dynamic

    with tempfile.TemporaryDirectory() as tmp:
        convs = Path(tmp) / "motion-conv-int8.onnx"
        quantize_convs(src, convs, calibration, keep_fp32=output_convs(src))
        quantize_dynamic(str(convs), str(dst), op_types_to_quantize=["MatMul"], weight_type=QuantType.QInt8)


def _sessions(export_dir: Path, models: dict) -> dict:
    """Geometry and motion sessions of the files ``models`` (a manifest's) names in ``export_dir``."""
    import onnxruntime as ort

    from .runtime import session_options

    return {
        n: ort.InferenceSession(str(export_dir / e["file"]), session_options(1), providers=["CPUExecutionProvider"])
        for n, e in models.items()
        if e is not None and n != "camera"
    }


def measure_error(fp32_dir: Path, int8_dir: Path, frames: Sequence) -> dict[str, float]:
    """Median errors of the int8 heads against the fp32 heads on ``frames``' latents:
    ``depth_median_rel`` (|d8 - d32| / d32), ``scaled_depth_median_rel`` (the same of the
    scaled geometry head, at its worse scale), ``motion_median_of_scene`` (‖ΔP8 - ΔP32‖ / scene
    scale), ``scene_scale`` (median ‖P‖ of the fp32 points, in the reference camera's frame), and
    ``motion_fp32_median_of_scene`` (the fp32 ΔP's own size, so a small error can be judged)."""
    feeds = head_feeds(frames)
    models = read_manifest(fp32_dir)["models"]  # the int8 export has the same file names
    a, b = _sessions(fp32_dir, models), _sessions(int8_dir, models)
    rel, pts = [], []
    for f in feeds["geometry"]:
        d32, p32 = a["geometry"].run(["depth", "points"], f)
        (d8,) = b["geometry"].run(["depth"], f)
        rel.append((np.abs(d8 - d32) / np.maximum(np.abs(d32), 1e-12)).ravel())
        pts.append(np.linalg.norm(p32, axis=-1).ravel())
    scale = float(np.median(np.concatenate(pts)))
    out = {"depth_median_rel": float(np.median(np.concatenate(rel))), "scene_scale": scale}
    if "geometry_scaled" in a:  # the worse of its scales
        by_size: dict[tuple, list] = {}
        for f in feeds["geometry_scaled"]:
            (d32,) = a["geometry_scaled"].run(["depth"], f)
            (d8,) = b["geometry_scaled"].run(["depth"], f)
            by_size.setdefault(f["output_grid"].shape, []).append(
                (np.abs(d8 - d32) / np.maximum(np.abs(d32), 1e-12)).ravel()
            )
        out["scaled_depth_median_rel"] = max(float(np.median(np.concatenate(r))) for r in by_size.values())
    if "motion" in a and feeds["motion"]:
        err, size = [], []
        for f in feeds["motion"]:
            (m32,) = a["motion"].run(["motion"], f)
            (m8,) = b["motion"].run(["motion"], f)
            err.append(np.linalg.norm(m8 - m32, axis=-1).ravel())
            size.append(np.linalg.norm(m32, axis=-1).ravel())
        out["motion_median_of_scene"] = float(np.median(np.concatenate(err))) / scale
        out["motion_fp32_median_of_scene"] = float(np.median(np.concatenate(size))) / scale
    return {k: float(f"{v:.3g}") for k, v in out.items()}


def quantize_export(fp32_dir: Path, out_dir: Path, calibration: Sequence, held_out: Sequence) -> dict[str, Any]:
    """Write the int8 export of the fp32 export ``fp32_dir`` into ``out_dir``: calibrated on
    ``calibration`` (FrameLatent records), error measured on ``held_out``; returns its manifest."""
    fp32_dir, out_dir = Path(fp32_dir), Path(out_dir)
    manifest = check_export(fp32_dir)
    if (manifest.get("options") or {}).get("fp16"):
        raise ValueError("int8 quantisation starts from an fp32 export, not an fp16 one")
    out_dir.mkdir(parents=True, exist_ok=True)
    feeds = head_feeds(calibration)
    models = manifest["models"]
    for name in HEAD_NAMES:
        entry = models[name]
        if entry is None:
            continue
        src, dst = fp32_dir / entry["file"], out_dir / entry["file"]
        if name in ("geometry", "geometry_scaled"):
            quantize_convs(src, dst, feeds[name])
        elif name == "motion":
            quantize_motion(src, dst, feeds[name])
        else:
            shutil.copyfile(src, dst)
        entry["files"] = {dst.name: {"bytes": dst.stat().st_size, "sha256": file_digest(dst)}}
        entry["precision"] = METHODS[name]
        log.info("int8: %s.onnx %s", name, METHODS[name])
    error = measure_error(fp32_dir, out_dir, held_out)
    within = (
        error["depth_median_rel"] <= DEPTH_BOUND
        and error.get("scaled_depth_median_rel", 0.0) <= DEPTH_BOUND
        and error.get("motion_median_of_scene", 0.0) <= MOTION_BOUND
    )
    if not within:  # served anyway (it was asked for), but never silently
        log.warning(
            "int8 heads exceed the error bounds against fp32 on the held-out scene (%s; bounds: depth %s, ΔP %s "
            "of the scene scale): serve fp32 (FOURRC_HEAD_PRECISION=fp32) for this checkpoint",
            error,
            DEPTH_BOUND,
            MOTION_BOUND,
        )
    manifest["options"] = {**manifest.get("options", {}), "int8": True}
    manifest["quantization"] = {
        "methods": {n: METHODS[n] for n in HEAD_NAMES if models[n] is not None},
        "calibration": f"the model's own latents of synthetic scene {CALIBRATION_SEED} "
        f"({len(calibration)} frames, stored as float16)",
        "error_vs_fp32": error,
        "error_on": f"held-out synthetic scene {CHECK_SEED} ({len(held_out)} frames, stored as float16)",
        "bounds": {
            "depth_median_rel": DEPTH_BOUND,
            "scaled_depth_median_rel": DEPTH_BOUND,
            "motion_median_of_scene": MOTION_BOUND,
        },
        "within_bounds": within,
        "library": "onnxruntime.quantization",
    }
    write_manifest(out_dir, manifest)
    log.info("int8 export error vs fp32: %s", error)
    return manifest


def quantize_model_export(model: Any, fp32_dir: Path, out_dir: Path) -> dict[str, Any]:
    """``quantize_export`` with the model's own calibration and held-out scene latents."""
    res = serving_resolution(model)
    return quantize_export(
        fp32_dir,
        out_dir,
        scene_latents(model, CALIBRATION_SEED, resolution=res),
        scene_latents(model, CHECK_SEED, resolution=res),
    )
