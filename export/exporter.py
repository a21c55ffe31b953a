"""Export the heads of a ``FourRC`` model to ONNX (``torch.onnx.export(dynamo=True)``, torch >= 2.9).

``export_heads(model, out_dir, checkpoint_hash=...)`` writes ``geometry.onnx``,
``geometry_scaled.onnx`` (the same head answering at 1/2 or 1/4 of the image size),
``camera.onnx``, ``motion.onnx`` (when the model has a motion head) and ``manifest.json``;
``ensure_export`` does it once per checkpoint into a cache folder, atomically.

How:

- Each head is wrapped in a small module with positional tensor inputs and a tuple of outputs in
  the manifest's order, traced with ``torch.export.export(strict=False)`` with ``Dim``-typed
  batch and patch-grid dims (example sizes batch 2, grid 3x5: >= 2 and pairwise different, so
  nothing specialises), then translated with ``torch.onnx.export`` at a pinned opset.
- ``geometry_scaled.onnx`` takes the output size as the *shape* of an input, ``output_grid``
  (B, Ho, Wo) uint8 (its values are never read): a traced graph can size its resamplings only
  from shapes, one graph then serves every scale, and the server's batcher, which merges calls
  whose inputs have equal trailing shapes, never merges two scales.  Its batch dim is the
  tokens' because the batcher splits and concatenates every input along axis 0.
- The grid dims have a minimum of 3: DualDPT's stride-2 conv gives a ceil(h/2) level, and for
  h < 3 that level has size 1, where broadcasting is traced differently (torch.export refuses
  ``min < 3`` with the guard ``1 + (h - 1) // 2 != 1``).  A 3-patch side is 42 pixels.
- Node metadata (stack traces, fx node names with process-global counters) is stripped, which
  makes the files reproducible and keeps machine paths out of them.
- After writing, each model is run in ONNX Runtime on seeded random latents at two shapes that
  differ from the export shape and compared with PyTorch eager; outside the tolerance the export
  fails (:class:`ExportParityError`) and no manifest is written.  The measured errors go into the
  manifest.
- ``fp16=True``: the heavy parts run in half precision inside the graph (DualDPT; the motion
  transformer blocks and DPT), while the graph inputs/outputs, the token projections, the time
  embedding, the camera decoder, pose decoding and unprojection stay fp32.  It is a torch-side
  ``.half()`` of those submodules with casts around them (no extra dependency).  On CPU it is
  slower than fp32 (ORT inserts casts around the fp16 ops it has no kernels for): meant for the
  CUDA / TensorRT providers.
"""

from __future__ import annotations

import contextlib
import copy
import errno
import logging
import os
import shutil
import tempfile
import time
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from .manifest import (
    FORMAT_VERSION,
    HEAD_NAMES,
    MIN_GRID,
    MIN_OUTPUT_SIDE,
    SCALED_DIVISORS,
    ExportError,
    ExportParityError,
    check_export,
    file_digest,
    write_manifest,
)

log = logging.getLogger("fourrc.export")

OPSET = 20
EXPORTER = "dynamo"
EXPORT_SHAPE = {"batch": 2, "h": 3, "w": 5}
# (batch, h, w) of the export-time parity check: both differ from EXPORT_SHAPE.
CHECK_SHAPES: tuple[tuple[int, int, int], ...] = ((1, 4, 6), (3, 5, 3))
CHECK_SEED = 0
PATCH_SIZE = 14

# (atol, rtol) of the export-time check, np.allclose semantics: |ort - eager| <= atol + rtol·|eager|.
TOLERANCE_FP32 = (1e-4, 1e-3)
# fp16 (half-precision DualDPT / motion transformer + DPT, fp32 I/O): 10 fp16 ulps relative
# (rtol 1e-2) on top of a small absolute term for values near 0.
TOLERANCE_FP16 = (1e-2, 1e-2)

GEOMETRY_OUTPUTS = ("depth", "depth_conf", "rays", "ray_conf", "extrinsics", "intrinsics", "points")
CAMERA_OUTPUTS = ("extrinsics", "intrinsics")
MOTION_OUTPUTS = ("motion", "motion_conf")
LARGE_MODEL_BYTES = 2 * 1024**3  # protobuf's limit: above it the weights go to <name>.onnx.data


# --------------------------------------------------------------------------------------------
# Export wrappers: positional inputs, tuple outputs in manifest order
# --------------------------------------------------------------------------------------------


def _map_tensors(obj: Any, fn: Callable[[torch.Tensor], torch.Tensor]) -> Any:
    if isinstance(obj, torch.Tensor):
        return fn(obj)
    if isinstance(obj, (list, tuple)):
        return type(obj)(_map_tensors(o, fn) for o in obj)
    if isinstance(obj, dict):
        return {k: _map_tensors(v, fn) for k, v in obj.items()}
    return obj


class HalfPrecision(nn.Module):
    """Runs ``module`` in fp16: floating tensor arguments are cast to half on the way in, floating
    results back to fp32 on the way out (so the caller's dtypes do not change)."""

    def __init__(self, module: nn.Module) -> None:
        super().__init__()
        self.inner = module.half()

    def forward(self, *args: Any) -> Any:
        args = _map_tensors(args, lambda t: t.half() if t.is_floating_point() else t)
        out = self.inner(*args)
        return _map_tensors(out, lambda t: t.float() if t.is_floating_point() else t)


class GeometryGraph(nn.Module):
    """``(patch_tokens (B,4,h,w,2C), camera_token (B,2C)) -> GEOMETRY_OUTPUTS``."""

    def __init__(self, head: nn.Module) -> None:
        super().__init__()
        self.head = head

    def forward(self, patch_tokens: torch.Tensor, camera_token: torch.Tensor):
        out = self.head(patch_tokens, camera_token)
        return tuple(out[k] for k in GEOMETRY_OUTPUTS)


class GeometryScaledGraph(nn.Module):
    """``(patch_tokens (B,4,h,w,2C), camera_token (B,2C), output_grid (B,Ho,Wo) uint8) ->
    GEOMETRY_OUTPUTS`` with every map at (Ho, Wo), the shape of ``output_grid`` (its values are
    not read), and the intrinsics in pixels of that grid."""

    def __init__(self, head: nn.Module) -> None:
        super().__init__()
        self.head = head

    def forward(self, patch_tokens: torch.Tensor, camera_token: torch.Tensor, output_grid: torch.Tensor):
        out = self.head(patch_tokens, camera_token, out_size=(output_grid.shape[1], output_grid.shape[2]))
        return tuple(out[k] for k in GEOMETRY_OUTPUTS)


class CameraGraph(nn.Module):
    """``(camera_token (B,2C), image_size (2,) int64 [H, W]) -> (extrinsics (B,3,4), intrinsics (B,3,3))``:
    the camera decoder and the pose decoding of the geometry head, without the DualDPT."""

    def __init__(self, camera: nn.Module) -> None:
        super().__init__()
        self.camera = camera

    def forward(self, camera_token: torch.Tensor, image_size: torch.Tensor):
        from fourrc.model.geometry import pose_encoding_to_extri_intri

        pose = self.camera(camera_token)
        hw = image_size.to(pose.dtype)
        return pose_encoding_to_extri_intri(pose, (hw[0], hw[1]))


class MotionGraph(nn.Module):
    """``(source_tokens, target_tokens (B,4,h,w,2C), target_time_token (B,4,2C)) -> (motion, motion_conf)``."""

    def __init__(self, head: nn.Module) -> None:
        super().__init__()
        self.head = head

    def forward(self, source_tokens: torch.Tensor, target_tokens: torch.Tensor, target_time_token: torch.Tensor):
        out = self.head(source_tokens, target_tokens, target_time_token)
        return tuple(out[k] for k in MOTION_OUTPUTS)


def _half_geometry(head: nn.Module) -> nn.Module:
    head = copy.deepcopy(head)
    if not isinstance(getattr(head, "dpt", None), nn.Module):
        raise ExportError("fp16 export: the geometry head has no .dpt submodule to run in half precision")
    head.dpt = HalfPrecision(head.dpt)
    return head


def _half_motion(head: nn.Module) -> nn.Module:
    head = copy.deepcopy(head)
    if not isinstance(getattr(head, "dpt", None), nn.Module):
        raise ExportError("fp16 export: the motion head has no .dpt to run in half precision")
    if isinstance(getattr(head, "decoder", None), nn.Module):  # the released design's MotionDecoder
        head.decoder = HalfPrecision(head.decoder)
    elif isinstance(getattr(head, "blocks", None), nn.ModuleList):  # fourrc's first design
        head.blocks = nn.ModuleList([HalfPrecision(b) for b in head.blocks])
    else:
        raise ExportError("fp16 export: the motion head has no .decoder / .blocks to run in half precision")
    head.dpt = HalfPrecision(head.dpt)
    return head


# --------------------------------------------------------------------------------------------
# Specs of the three graphs
# --------------------------------------------------------------------------------------------


class _GraphSpec:
    def __init__(
        self,
        name: str,
        module: nn.Module,
        reference: nn.Module,
        input_names: Sequence[str],
        output_names: Sequence[str],
        make_inputs: Callable[..., tuple],
        dynamic: dict,
        precision: str,
        notes: dict[str, str],
        variants: Sequence[dict[str, Any]] = ({},),
    ):
        """``make_inputs(batch, h, w, generator, **variant)``: the export traces ``variants[0]``, the
        parity check runs every variant at every shape (the scaled graph: each divisor)."""
        self.name, self.module, self.reference = name, module, reference
        self.input_names, self.output_names = tuple(input_names), tuple(output_names)
        self.make_inputs, self.dynamic, self.precision, self.notes = make_inputs, dynamic, precision, notes
        self.variants = tuple(variants)


def _tokens(gen, *shape) -> torch.Tensor:
    return torch.randn(*shape, generator=gen) if gen is not None else torch.randn(*shape)


def _graph_specs(
    geometry_head: nn.Module, motion_head: nn.Module | None, feature_dim: int, fp16: bool
) -> list[_GraphSpec]:
    D = torch.export.Dim
    batch = D("batch", min=1)
    h = D("h", min=MIN_GRID)
    w = D("w", min=MIN_GRID)
    C2 = feature_dim

    def geo_inputs(b, hh, ww, gen):
        return (_tokens(gen, b, 4, hh, ww, C2), _tokens(gen, b, C2))

    # The export traces SCALED_DIVISORS[0] (at EXPORT_SHAPE: 21 x 35, no size equal to another
    # dim); the parity check runs every divisor at every CHECK_SHAPES entry.
    def scaled_inputs(b, hh, ww, gen, divisor):
        from .runtime import output_grid

        return (*geo_inputs(b, hh, ww, gen), torch.from_numpy(output_grid(b, hh, ww, divisor)))

    Ho = D("Ho", min=MIN_OUTPUT_SIDE)
    Wo = D("Wo", min=MIN_OUTPUT_SIDE)

    def cam_inputs(b, hh, ww, gen):
        return (_tokens(gen, b, C2), torch.tensor([PATCH_SIZE * hh, PATCH_SIZE * ww], dtype=torch.int64))

    def mot_inputs(b, hh, ww, gen):
        return (_tokens(gen, b, 4, hh, ww, C2), _tokens(gen, b, 4, hh, ww, C2), _tokens(gen, b, 4, C2))

    specs = [
        _GraphSpec(
            "geometry",
            GeometryGraph(_half_geometry(geometry_head) if fp16 else geometry_head),
            GeometryGraph(geometry_head),
            ("patch_tokens", "camera_token"),
            GEOMETRY_OUTPUTS,
            geo_inputs,
            {"patch_tokens": {0: batch, 2: h, 3: w}, "camera_token": {0: batch}},
            "fp16 DualDPT; fp32 I/O, camera decoder, pose decoding, unprojection" if fp16 else "fp32",
            {
                "rays": "channels 0-2 world direction, 3-5 origin",
                "extrinsics": "world-to-camera [R|t]",
                "intrinsics": "pixels of the (H, W) = (14h, 14w) processed image",
                "points": "world = unproject(depth, intrinsics, extrinsics)",
            },
        ),
        _GraphSpec(
            "geometry_scaled",
            GeometryScaledGraph(_half_geometry(geometry_head) if fp16 else geometry_head),
            GeometryScaledGraph(geometry_head),
            ("patch_tokens", "camera_token", "output_grid"),
            GEOMETRY_OUTPUTS,
            scaled_inputs,
            {
                "patch_tokens": {0: batch, 2: h, 3: w},
                "camera_token": {0: batch},
                "output_grid": {0: batch, 1: Ho, 2: Wo},
            },
            "fp16 DualDPT; fp32 I/O, camera decoder, pose decoding, unprojection" if fp16 else "fp32",
            {
                "output_grid": "uint8 (B, Ho, Wo), values unused: its shape is the output size, (14h // k, 14w // k) "
                "at scale 1/k, k >= 2 (Ho < 8h, Wo < 8w)",
                "depth": "(B, Ho, Wo): the DualDPT's refinenet1 resamples to (Ho, Wo) and its last stages run there",
                "rays": "(B, Ho, Wo, 6): channels 0-2 world direction, 3-5 origin",
                "extrinsics": "world-to-camera [R|t], equal to geometry.onnx's",
                "intrinsics": "pixels of the (Ho, Wo) grid: align-corners, grid pixel j at image pixel "
                "j·(W−1)/(Wo−1) (rows alike)",
                "points": "world = unproject(depth, intrinsics, extrinsics) on the (Ho, Wo) grid",
            },
            variants=[{"divisor": k} for k in SCALED_DIVISORS],
        ),
        _GraphSpec(
            "camera",
            CameraGraph(geometry_head.camera),
            CameraGraph(geometry_head.camera),
            ("camera_token", "image_size"),
            CAMERA_OUTPUTS,
            cam_inputs,
            {"camera_token": {0: batch}, "image_size": None},
            "fp32",
            {
                "image_size": "int64 [H, W] of the processed image (H = 14h, W = 14w; FrameLatent.image_size), "
                "shared by the whole batch; the intrinsics are in its pixels",
                "extrinsics": "world-to-camera [R|t], equal to geometry.onnx's",
            },
        ),
    ]
    if motion_head is not None:
        specs.append(
            _GraphSpec(
                "motion",
                MotionGraph(_half_motion(motion_head) if fp16 else motion_head),
                MotionGraph(motion_head),
                ("source_tokens", "target_tokens", "target_time_token"),
                MOTION_OUTPUTS,
                mot_inputs,
                {
                    "source_tokens": {0: batch, 2: h, 3: w},
                    "target_tokens": {0: batch, 2: h, 3: w},
                    "target_time_token": {0: batch},
                },
                "fp16 transformer blocks and DPT; fp32 I/O" if fp16 else "fp32",
                {
                    "motion": "ΔP in world coordinates: P_i(τ) = points_i + motion",
                    "batch": "pair b = (source b, target b)",
                    "target_time_token": "the target frame's time token of each of the 4 out layers",
                },
            )
        )
    return specs


# --------------------------------------------------------------------------------------------
# Export of one graph
# --------------------------------------------------------------------------------------------


def _strip_metadata(model) -> None:
    """Drop node metadata / doc strings (stack traces with paths, fx names with global counters)."""
    import onnx_ir as ir

    graphs = [model.graph, *model.functions.values()]
    for g in graphs:
        for node in ir.traversal.RecursiveGraphIterator(g):
            node.metadata_props.clear()
            node.doc_string = None
        g.metadata_props.clear()
        for v in [*g.inputs, *g.outputs, *getattr(g, "initializers", {}).values()]:
            v.metadata_props.clear()
    model.metadata_props.clear()
    model.doc_string = None


def _name_dynamic_axes(prog, spec: _GraphSpec) -> None:
    """torch.export names symbolic dims s0, s1, ... (counters); give them the Dim names instead
    (``batch``, ``h``, ``w``; outputs then read e.g. ``14*h``)."""
    mapping = {}
    for value, name in zip(prog.model.graph.inputs, spec.input_names):
        for axis, dim in (spec.dynamic.get(name) or {}).items():
            sym = value.shape[axis]
            if getattr(sym, "value", None) is not None:
                mapping[sym.value] = dim.__name__
    prog.rename_axes(mapping)


def _opset_of(path: Path) -> int | None:
    import onnx

    m = onnx.load(str(path), load_external_data=False)
    return next((int(o.version) for o in m.opset_import if o.domain in ("", "ai.onnx")), None)


def _io_specs(path: Path) -> tuple[list[dict], list[dict]]:
    import onnx

    m = onnx.load(str(path), load_external_data=False)
    np_name = {
        onnx.TensorProto.FLOAT: "float32",
        onnx.TensorProto.FLOAT16: "float16",
        onnx.TensorProto.INT64: "int64",
        onnx.TensorProto.INT32: "int32",
        onnx.TensorProto.UINT8: "uint8",
    }

    def spec(v):
        t = v.type.tensor_type
        shape = [d.dim_param if d.HasField("dim_param") else int(d.dim_value) for d in t.shape.dim]
        return {"name": v.name, "dtype": np_name[t.elem_type], "shape": shape}

    return [spec(v) for v in m.graph.input], [spec(v) for v in m.graph.output]


def _export_graph(spec: _GraphSpec, out_dir: Path, opset: int) -> dict[str, Any]:
    args = spec.make_inputs(
        EXPORT_SHAPE["batch"],
        EXPORT_SHAPE["h"],
        EXPORT_SHAPE["w"],
        torch.Generator().manual_seed(CHECK_SEED),
        **spec.variants[0],
    )
    dynamic = dict(spec.dynamic)
    # "torchvision is not installed. Skipping torchvision::nms" etc.: noise for these heads.
    registration_log = logging.getLogger("torch.onnx._internal.exporter._registration")
    level = registration_log.level
    registration_log.setLevel(logging.ERROR)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ep = torch.export.export(spec.module.eval(), args, dynamic_shapes=dynamic, strict=False)
            prog = torch.onnx.export(
                ep,
                args,
                input_names=list(spec.input_names),
                output_names=list(spec.output_names),
                opset_version=opset,
                dynamo=True,
                optimize=True,
                verbose=False,
            )
    finally:
        registration_log.setLevel(level)
    _name_dynamic_axes(prog, spec)
    _strip_metadata(prog.model)
    path = out_dir / f"{spec.name}.onnx"
    for stale in out_dir.glob(f"{spec.name}.onnx*"):  # e.g. a .data sidecar of an earlier export
        stale.unlink()
    prog.save(path, external_data=False)  # > 2 GB: onnxscript switches to <name>.onnx.data itself
    files = sorted(p.name for p in out_dir.iterdir() if p.name == path.name or p.name.startswith(path.name + "."))
    # The converter only logs when it cannot reach the opset asked for, and keeps its own.
    written = _opset_of(path)
    if written != opset:
        raise ExportError(
            f"{spec.name}: asked for ONNX opset {opset}, the exporter wrote opset {written} "
            f"(use one it supports, e.g. the default {OPSET})"
        )
    inputs, outputs = _io_specs(path)
    return {
        "file": path.name,
        "files": {f: {"bytes": (out_dir / f).stat().st_size, "sha256": file_digest(out_dir / f)} for f in files},
        "inputs": inputs,
        "outputs": outputs,
        "precision": spec.precision,
        "notes": spec.notes,
    }


def _sig(x: float) -> float:
    return float(f"{x:.3g}")


def _check_parity(spec: _GraphSpec, path: Path, tolerance: tuple[float, float]) -> dict[str, Any]:
    """ORT (CPU, 1 thread: deterministic) vs PyTorch eager fp32 at CHECK_SHAPES, seeded latents."""
    import onnxruntime as ort

    from .runtime import session_options

    atol, rtol = tolerance
    sess = ort.InferenceSession(str(path), sess_options=session_options(threads=1), providers=["CPUExecutionProvider"])
    gen = torch.Generator().manual_seed(CHECK_SEED)
    max_abs: dict[str, float] = {n: 0.0 for n in spec.output_names}
    worst = 0.0
    for (b, hh, ww), variant in ((shape, v) for shape in CHECK_SHAPES for v in spec.variants):
        args = spec.make_inputs(b, hh, ww, gen, **variant)
        with torch.inference_mode():
            ref = spec.reference.eval()(*args)
        got = sess.run(list(spec.output_names), {n: a.numpy() for n, a in zip(spec.input_names, args)})
        where = f"(batch, h, w) = {(b, hh, ww)}" + "".join(f", {k} {v}" for k, v in variant.items())
        for name, r, g in zip(spec.output_names, ref, got):
            r = r.numpy()
            if r.shape != g.shape:
                raise ExportParityError(
                    f"{spec.name}.onnx: {name} has shape {g.shape} at {where}, PyTorch gives {r.shape}"
                )
            if not np.isfinite(g).all():
                raise ExportParityError(f"{spec.name}.onnx: non-finite {name} at {where}")
            diff = np.abs(g.astype(np.float64) - r.astype(np.float64))
            max_abs[name] = max(max_abs[name], float(diff.max()))
            worst = max(worst, float((diff / (atol + rtol * np.abs(r.astype(np.float64)))).max()))
    result = {
        "atol": atol,
        "rtol": rtol,
        "reference": "PyTorch eager fp32",
        "inputs": f"seeded standard-normal latents (seed {CHECK_SEED})",
        "shapes": [{"batch": b, "h": hh, "w": ww, **v} for b, hh, ww in CHECK_SHAPES for v in spec.variants],
        "max_abs_err": {k: _sig(v) for k, v in max_abs.items()},
        # max over elements of |ort - eager| / (atol + rtol·|eager|); <= 1 passes.
        "worst_ratio": _sig(worst),
    }
    if worst > 1.0:
        raise ExportParityError(
            f"{spec.name}.onnx differs from PyTorch eager beyond atol={atol}, rtol={rtol}: "
            f"worst ratio {worst:.3g}, max abs errors {result['max_abs_err']}"
        )
    return result


# --------------------------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------------------------


def _versions() -> dict[str, str]:
    import onnx
    import onnxruntime
    import onnxscript

    import fourrc

    return {
        "fourrc": fourrc.__version__,
        "torch": torch.__version__,
        "onnx": onnx.__version__,
        "onnxruntime": onnxruntime.__version__,
        "onnxscript": onnxscript.__version__,
    }


def _model_heads(model: Any) -> tuple[nn.Module, nn.Module | None, int, dict | None]:
    geometry = getattr(model, "geometry_head", None)
    if geometry is None:
        raise ExportError(f"{type(model).__name__} has no geometry_head: expected a fourrc.model.FourRC")
    motion = getattr(model, "motion_head", None)
    if motion is not None and getattr(model, "has_motion", True) is False:
        motion = None  # a motion head without the time token cannot be fed
    config = getattr(model, "config", None)
    preset = getattr(model, "preset", None) or getattr(config, "arch", None)
    if preset is not None:
        feature_dim = int(preset.feature_dim)
    else:
        feature_dim = int(geometry.camera.fc_t.in_features)
    cfg = config.to_dict() if hasattr(config, "to_dict") else None
    return geometry, motion, feature_dim, cfg


def _on_cpu(module: nn.Module | None) -> nn.Module | None:
    """The module itself when it lives on the CPU, else a CPU copy (the export traces on CPU)."""
    if module is None:
        return None
    tensors = [*module.parameters(), *module.buffers()]
    if all(t.device.type == "cpu" for t in tensors):
        return module
    return copy.deepcopy(module).cpu()


@contextlib.contextmanager
def _eval_mode(*modules: nn.Module | None):
    states = [(m, m.training) for m in modules if m is not None]
    for m, _ in states:
        m.eval()
    try:
        yield
    finally:
        for m, was in states:
            m.train(was)


def export_heads(
    model: Any,
    out_dir: str | os.PathLike,
    *,
    checkpoint_hash: str,
    preset: str | None = None,
    fp16: bool = False,
    opset: int = OPSET,
) -> dict[str, Any]:
    """Export the heads of ``model`` (a ``FourRC``: ``.geometry_head``, ``.motion_head`` or None)
    into ``out_dir`` (created; existing files of the same names are overwritten) and return the
    manifest it wrote.  ``checkpoint_hash``: ``CheckpointInfo.hash`` of the weights.

    Raises :class:`ExportParityError` (no manifest written) when ONNX Runtime and PyTorch disagree.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    geometry, motion, feature_dim, cfg = _model_heads(model)
    geometry, motion = _on_cpu(geometry), _on_cpu(motion)
    if preset is None:
        preset = cfg.get("preset") if cfg else None
    tolerance = TOLERANCE_FP16 if fp16 else TOLERANCE_FP32
    models: dict[str, Any] = {name: None for name in HEAD_NAMES}
    with _eval_mode(geometry, motion):
        specs = _graph_specs(geometry, motion, feature_dim, fp16)
        for k, spec in enumerate(specs, 1):
            log.info("exporting %s.onnx (%d of %d) ...", spec.name, k, len(specs))
            t0 = time.perf_counter()
            entry = _export_graph(spec, out_dir, opset)
            entry["parity"] = _check_parity(
                spec, out_dir / entry["file"], TOLERANCE_FP32 if spec.name == "camera" else tolerance
            )
            log.info(
                "exported %s.onnx (opset %d%s) in %.1f s, parity worst ratio %s",
                spec.name,
                opset,
                ", fp16" if fp16 else "",
                time.perf_counter() - t0,
                entry["parity"]["worst_ratio"],
            )
            models[spec.name] = entry
    absent = (
        {}
        if motion is not None
        else {"motion": "the checkpoint has no motion head (a DA3-style geometry-only model): geometry and camera only"}
    )
    manifest = {
        "format_version": FORMAT_VERSION,
        "checkpoint": {"hash": checkpoint_hash, "preset": preset, "config": cfg},
        "exporter": EXPORTER,
        "opset": opset,
        "versions": _versions(),
        "options": {"fp16": bool(fp16)},
        "dims": {
            "batch": {"min": 1, "max": None, "meaning": "frames (geometry, camera) or (source, target) pairs (motion)"},
            "h": {"min": MIN_GRID, "max": None, "meaning": "patch rows, H = 14h", "patch_size": PATCH_SIZE},
            "w": {"min": MIN_GRID, "max": None, "meaning": "patch columns, W = 14w", "patch_size": PATCH_SIZE},
            "Ho": {
                "min": MIN_OUTPUT_SIDE,
                "max": None,
                "meaning": "rows of geometry_scaled's maps: 14h // k at scale 1/k",
                "divisors": list(SCALED_DIVISORS),
            },
            "Wo": {
                "min": MIN_OUTPUT_SIDE,
                "max": None,
                "meaning": "columns of geometry_scaled's maps: 14w // k at scale 1/k",
                "divisors": list(SCALED_DIVISORS),
            },
            "feature_dim": feature_dim,
            "static": "all other dims; no dim had to be fixed, so one export serves every resolution and aspect ratio",
        },
        "per_shape": False,
        "heads": sorted(n for n, e in models.items() if e is not None),
        "absent": absent,
        "models": models,
        "export_shape": dict(EXPORT_SHAPE),
    }
    write_manifest(out_dir, manifest)
    return manifest


def cache_key(checkpoint_hash: str, fp16: bool = False, opset: int = OPSET, int8: bool = False) -> str:
    """The cache folder's name: the checkpoint hash, ``-fp16`` or ``-int8``, and ``-opsetN`` for a
    non-default opset (so that ``fourrc heads --cache --opset N`` and the server's default export
    coexist)."""
    precision = "-fp16" if fp16 else "-int8" if int8 else ""
    return f"{checkpoint_hash}{precision}{'' if opset == OPSET else f'-opset{opset}'}"


def made_by(opset: int = OPSET) -> dict[str, Any]:
    """What a cached export must have been made by to be reused: this fourrc, at this opset."""
    import fourrc

    return {"fourrc": fourrc.__version__, "opset": opset}


def _valid(path: Path, checkpoint_hash: str, fp16: bool, opset: int = OPSET, int8: bool = False) -> bool:
    try:
        check_export(path, checkpoint_hash=checkpoint_hash, fp16=fp16, made_by=made_by(opset), int8=int8)
        return True
    except ExportError:
        return False


def set_published_mode(tmp: Path) -> None:
    """``mkdtemp`` makes its folder 0700: an export renamed into place as is could be read by its
    owner only (an image run under another UID, a cache shared between users).  Make it 0755,
    as its files are 0644.  (Not from the umask: reading it means setting it, process-wide, and
    the server exports in a thread.)"""
    os.chmod(tmp, 0o755)


def publish_export(
    tmp_dir: Path, final: Path, checkpoint_hash: str, fp16: bool, opset: int = OPSET, int8: bool = False
) -> Path:
    """Move a finished export ``tmp_dir`` to ``final`` atomically (one ``rename``).

    When ``final`` already holds a valid export (another process won the race) ``tmp_dir`` is
    removed and ``final`` is returned; an invalid ``final`` (old format, other checkpoint, broken)
    is moved aside and replaced.  Readers never see a half-written ``final``.
    """
    set_published_mode(tmp_dir)
    for _ in range(3):
        try:
            os.rename(tmp_dir, final)
            return final
        except OSError as exc:
            if exc.errno not in (errno.EEXIST, errno.ENOTEMPTY, errno.EISDIR, errno.ENOTDIR):
                raise
        if _valid(final, checkpoint_hash, fp16, opset, int8):
            shutil.rmtree(tmp_dir, ignore_errors=True)
            return final
        trash = final.with_name(f".{final.name}.old-{os.getpid()}-{os.urandom(4).hex()}")
        try:
            os.rename(final, trash)
        except FileNotFoundError:
            continue
        shutil.rmtree(trash, ignore_errors=True)
    raise ExportError(f"could not publish the export to {final}")


@contextlib.contextmanager
def _lock(path: Path):
    """An advisory inter-process lock (POSIX flock) so that concurrent starts export only once;
    correctness does not depend on it (publish_export is atomic on its own).  Yields whether the
    lock is held (False where there is no flock)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - non-POSIX
        yield False
        return
    with open(path, "a+") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield True
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def ensure_export(
    model: Any,
    checkpoint_info: Any,
    cache_dir: str | os.PathLike,
    fp16: bool = False,
    opset: int = OPSET,
    int8: bool = False,
) -> Path:
    """``cache_dir/<checkpoint hash>[-fp16|-int8]/``, exported on first use and reused afterwards,
    as long as it was made by this fourrc at this ``opset`` and every file has its sha256.

    ``int8``: the CPU int8 heads (:mod:`fourrc.export.quantize`), made from the fp32 export (which
    is ensured first, in its own folder) with the model's own calibration latents.

    ``checkpoint_info``: a ``CheckpointInfo`` (``.hash``, ``.preset``).  The export is written into
    a temporary folder beside the final one and renamed into place, so a concurrent process never
    sees a half-written export, and one that loses the race uses the winner's.
    """
    cache_dir = Path(cache_dir)
    cache_dir.mkdir(parents=True, exist_ok=True)
    if int8 and fp16:
        raise ExportError("int8 and fp16 exclude each other (int8 is made from the fp32 export)")
    key = cache_key(checkpoint_info.hash, fp16, opset, int8)
    final = cache_dir / key
    if _valid(final, checkpoint_info.hash, fp16, opset, int8):
        return final
    fp32 = ensure_export(model, checkpoint_info, cache_dir, opset=opset) if int8 else None
    with _lock(cache_dir / f".{key}.lock") as locked:
        if _valid(final, checkpoint_info.hash, fp16, opset, int8):  # another process finished while we waited
            return final
        if locked:  # every export of this key runs under the lock: these are of processes killed mid-export
            for leftover in cache_dir.glob(f".{key}.tmp-*"):
                shutil.rmtree(leftover, ignore_errors=True)
        log.info(
            "no ONNX heads for checkpoint %s in %s: exporting them once (a minute or more on a CPU; "
            "later starts reuse them)",
            checkpoint_info.hash[:12],
            cache_dir,
        )
        tmp = Path(tempfile.mkdtemp(prefix=f".{key}.tmp-", dir=cache_dir))
        try:
            if fp32 is not None:
                from .quantize import quantize_model_export

                quantize_model_export(model, fp32, tmp)
            else:
                export_heads(
                    model,
                    tmp,
                    checkpoint_hash=checkpoint_info.hash,
                    preset=getattr(checkpoint_info, "preset", None),
                    fp16=fp16,
                    opset=opset,
                )
            return publish_export(tmp, final, checkpoint_info.hash, fp16, opset, int8)
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
