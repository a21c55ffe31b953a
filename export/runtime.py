"""The ONNX Runtime side: one ``InferenceSession`` per head, created once and shared by all requests.

No torch here.  Usage (server start-up)::

    heads = load_heads(export_dir, checkpoint_hash=info.hash, threads=cores // workers)
    geo = heads.geometry.run({"patch_tokens": tokens, "camera_token": cam})   # fp32 numpy in/out
    half = heads.geometry_scaled.run({"patch_tokens": tokens, "camera_token": cam,
                                      "output_grid": output_grid(B, h, w, 2)})  # maps at (14h//2, 14w//2)
    cams = heads.camera.run({"camera_token": cam, "image_size": np.array([H, W], np.int64)})
    if heads.motion is not None:
        mot = heads.motion.run({"source_tokens": s, "target_tokens": t, "target_time_token": tt})

``HeadSession.run`` is safe to call from several threads at once (ONNX Runtime's ``Run`` is
thread-safe and releases the GIL); it holds no per-call state.  Inputs may be fp16 (the cached
latents): they are cast to the model's declared input dtype (fp32) on the way in, in the calling
thread (:func:`half_to_float`), so a server hands them over as stored.
"""

from __future__ import annotations

import functools
import logging
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import onnxruntime as ort

from .manifest import HEAD_NAMES, check_export

log = logging.getLogger("fourrc.export")

_DTYPES = {"float32": np.float32, "float16": np.float16, "int64": np.int64, "int32": np.int32, "uint8": np.uint8}
PATCH_SIZE = 14


def output_grid(batch: int, h: int, w: int, divisor: int) -> np.ndarray:
    """The ``output_grid`` input of ``geometry_scaled.onnx``: zeros (batch, 14h // divisor,
    14w // divisor) uint8; only its shape is read, the size of the maps at scale 1/divisor."""
    return np.zeros((batch, PATCH_SIZE * h // divisor, PATCH_SIZE * w // divisor), np.uint8)


# Execution providers in priority order; only the available ones are used.
PREFERRED_PROVIDERS = ("TensorrtExecutionProvider", "CUDAExecutionProvider", "CPUExecutionProvider")


def machine_cores() -> int:
    """CPU cores this process may use (affinity / container aware)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def session_options(threads: int = 0, spinning: bool = False) -> ort.SessionOptions:
    """Explicit ORT settings: ``intra_op_num_threads = threads or machine_cores()``, inter-op 1,
    sequential execution, all graph optimisations, intra-op spinning off by default (threads
    that spin between overlapping ``Run`` calls burn the cores other requests need)."""
    so = ort.SessionOptions()
    so.intra_op_num_threads = int(threads) if threads and threads > 0 else machine_cores()
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    so.add_session_config_entry("session.intra_op.allow_spinning", "1" if spinning else "0")
    so.log_severity_level = 3  # errors only
    return so


@functools.cache
def _cast_session() -> ort.InferenceSession:
    from onnx import TensorProto, helper

    graph = helper.make_graph(
        [helper.make_node("Cast", ["x"], ["y"], to=TensorProto.FLOAT)],
        "half_to_float",
        [helper.make_tensor_value_info("x", TensorProto.FLOAT16, None)],
        [helper.make_tensor_value_info("y", TensorProto.FLOAT, None)],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)], ir_version=8)
    return ort.InferenceSession(
        model.SerializeToString(), session_options(threads=1), providers=["CPUExecutionProvider"]
    )


def half_to_float(arr: np.ndarray) -> np.ndarray:
    """fp16 -> fp32, exactly as ``arr.astype(np.float32)`` (inf, NaN and subnormals included),
    through ONNX Runtime's vectorised Cast: numpy converts half precision element by element,
    ~1.7 ms for one 252 px frame's patch tokens (4, 18, 14, 768) against 0.07 ms here."""
    if arr.size == 0:
        return arr.astype(np.float32)
    return _cast_session().run(None, {"x": np.ascontiguousarray(arr)})[0]


def default_providers(export_dir: str | os.PathLike | None = None, fp16: bool = False) -> list:
    """TensorRT, then CUDA, then CPU, keeping those ``onnxruntime.get_available_providers()`` has.

    TensorRT gets an engine and timing cache (``<export_dir>/trt-cache``) because it builds an
    engine per new input-shape range, and FP16 when the export is fp16.
    """
    available = set(ort.get_available_providers())
    out: list = []
    for name in PREFERRED_PROVIDERS:
        if name not in available:
            continue
        if name == "TensorrtExecutionProvider" and export_dir is not None:
            cache = Path(export_dir) / "trt-cache"
            out.append(
                (
                    name,
                    {
                        "trt_engine_cache_enable": "True",
                        "trt_engine_cache_path": str(cache),
                        "trt_timing_cache_enable": "True",
                        "trt_timing_cache_path": str(cache),
                        "trt_fp16_enable": "True" if fp16 else "False",
                    },
                )
            )
        else:
            out.append(name)
    return out or ["CPUExecutionProvider"]


@dataclass(frozen=True)
class TensorSpec:
    """One model input or output: ``shape`` entries are ints (static) or names (symbolic, e.g.
    ``"batch"``, ``"h"``, ``"14*h"``)."""

    name: str
    dtype: str
    shape: tuple[int | str, ...]

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> TensorSpec:
        return cls(d["name"], d["dtype"], tuple(d["shape"]))


class HeadSession:
    """One head model in one ``InferenceSession``.

    ``name`` ("geometry" | "geometry_scaled" | "camera" | "motion"), ``input_names``, ``output_names``, ``inputs`` /
    ``outputs`` (:class:`TensorSpec`), ``providers`` (what the session really uses), ``session``.
    """

    def __init__(
        self,
        name: str,
        path: Path,
        entry: Mapping[str, Any],
        dims: Mapping[str, Any],
        options: ort.SessionOptions,
        providers: Sequence,
    ) -> None:
        self.name = name
        self.path = path
        self.inputs = tuple(TensorSpec.from_dict(d) for d in entry["inputs"])
        self.outputs = tuple(TensorSpec.from_dict(d) for d in entry["outputs"])
        self.input_names = tuple(s.name for s in self.inputs)
        self.output_names = tuple(s.name for s in self.outputs)
        self._dims = {k: v for k, v in dims.items() if isinstance(v, dict)}
        self.session = ort.InferenceSession(str(path), sess_options=options, providers=list(providers))
        self.providers = tuple(self.session.get_providers())
        got_in = tuple(i.name for i in self.session.get_inputs())
        got_out = tuple(o.name for o in self.session.get_outputs())
        if got_in != self.input_names or got_out != self.output_names:
            raise ValueError(
                f"{path}: model I/O {got_in} -> {got_out} does not match the manifest "
                f"{self.input_names} -> {self.output_names}"
            )

    def __repr__(self) -> str:
        return f"HeadSession({self.name!r}, inputs={self.input_names}, providers={self.providers})"

    def _feed(self, feeds: Mapping[str, Any]) -> dict[str, np.ndarray]:
        missing = [n for n in self.input_names if n not in feeds]
        extra = [n for n in feeds if n not in self.input_names]
        if missing or extra:
            raise ValueError(
                f"{self.name} head: expected inputs {list(self.input_names)}, missing {missing}, unexpected {extra}"
            )
        out = {}
        for spec in self.inputs:
            arr = feeds[spec.name]
            if spec.dtype == "float32" and getattr(arr, "dtype", None) == np.float16:
                arr = half_to_float(arr)
            arr = np.ascontiguousarray(arr, dtype=_DTYPES[spec.dtype])
            if arr.ndim != len(spec.shape):
                raise ValueError(f"{self.name} head: {spec.name} must have shape {list(spec.shape)}, got {arr.shape}")
            for size, want in zip(arr.shape, spec.shape):
                if isinstance(want, int) and size != want:
                    raise ValueError(
                        f"{self.name} head: {spec.name} must have shape {list(spec.shape)}, got {arr.shape}"
                    )
                lo = self._dims.get(want, {}).get("min") if isinstance(want, str) else None
                if lo is not None and size < lo:
                    raise ValueError(
                        f"{self.name} head: {spec.name} dim {want!r} = {size} is below the "
                        f"exported minimum {lo} (shape {arr.shape})"
                    )
            out[spec.name] = arr
        return out

    def run(self, feeds: Mapping[str, Any]) -> dict[str, np.ndarray]:
        """``{input name: array}`` -> ``{output name: array}`` (fp32 outputs); thread-safe."""
        results = self.session.run(list(self.output_names), self._feed(feeds))
        return dict(zip(self.output_names, results))

    @property
    def patch_size(self) -> int:
        """Pixels per patch side of the maps this head decodes (its export's ``dims``)."""
        return int(self._dims.get("h", {}).get("patch_size", PATCH_SIZE))

    def example_feeds(
        self, batch: int = 1, h: int | None = None, w: int | None = None, seed: int | None = None, divisor: int = 2
    ) -> dict[str, np.ndarray]:
        """Inputs of the declared shapes (zeros, or seeded normal noise): for warm-up and tests
        (``divisor``: the scale 1/divisor of an ``output_grid``)."""
        patch = self.patch_size
        sizes = {
            "batch": batch,
            "h": h if h is not None else int(self._dims.get("h", {}).get("min", 3)),
            "w": w if w is not None else int(self._dims.get("w", {}).get("min", 3)),
        }
        rng = np.random.default_rng(seed) if seed is not None else None
        feeds = {}
        for spec in self.inputs:
            if spec.name == "image_size":
                feeds[spec.name] = np.array([patch * sizes["h"], patch * sizes["w"]], np.int64)
                continue
            if spec.name == "output_grid":
                feeds[spec.name] = output_grid(batch, sizes["h"], sizes["w"], divisor)
                continue
            shape = tuple(d if isinstance(d, int) else sizes[d] for d in spec.shape)
            dtype = _DTYPES[spec.dtype]
            feeds[spec.name] = rng.standard_normal(shape).astype(dtype) if rng is not None else np.zeros(shape, dtype)
        return feeds


@dataclass
class HeadSessions:
    """The loaded head sessions of one export: ``geometry``, ``geometry_scaled`` (the geometry
    head at scale 1/2 or 1/4), ``camera``, ``motion`` (None when the checkpoint has no motion
    head), the ``manifest`` dict and the ``export_dir``."""

    export_dir: Path
    manifest: dict[str, Any]
    geometry: HeadSession
    geometry_scaled: HeadSession
    camera: HeadSession
    motion: HeadSession | None = None
    providers: tuple = field(default=())

    @property
    def scale_divisors(self) -> tuple[int, ...]:
        """The k of the scales 1/k this export answers: 1, then those of ``geometry_scaled``."""
        return (1, *self.manifest.get("dims", {}).get("Ho", {}).get("divisors", ()))

    @property
    def checkpoint_hash(self) -> str:
        return self.manifest["checkpoint"]["hash"]

    @property
    def has_motion(self) -> bool:
        return self.motion is not None

    def sessions(self) -> dict[str, HeadSession]:
        return {n: s for n in HEAD_NAMES if (s := getattr(self, n)) is not None}


def load_heads(
    export_dir: str | os.PathLike,
    checkpoint_hash: str | None = None,
    threads: int = 0,
    providers: Sequence | None = None,
    warmup: bool = True,
    spinning: bool = False,
) -> HeadSessions:
    """Open the export at ``export_dir``: one ``InferenceSession`` per head, each warmed up once.

    ``checkpoint_hash``: the ``CheckpointInfo.hash`` of the checkpoint the server loaded; an
    export made from another one raises :class:`StaleExportError` (None skips the check, e.g. for
    ``fourrc heads`` itself).  ``threads``: intra-op threads per session (0 = the machine's
    cores; with several worker processes pass cores // workers).  ``providers``: ORT execution
    providers in priority order (default :func:`default_providers`).
    """
    export_dir = Path(export_dir)
    manifest = check_export(export_dir, checkpoint_hash=checkpoint_hash)
    fp16 = bool(manifest.get("options", {}).get("fp16"))
    providers = list(providers) if providers is not None else default_providers(export_dir, fp16=fp16)
    options = session_options(threads, spinning=spinning)
    sessions: dict[str, HeadSession | None] = {}
    for name in HEAD_NAMES:
        entry = manifest["models"][name]
        if entry is None:
            sessions[name] = None
            continue
        sess = HeadSession(name, export_dir / entry["file"], entry, manifest.get("dims", {}), options, providers)
        if warmup:
            sess.run(sess.example_feeds())  # first run allocates the arenas
        sessions[name] = sess
    heads = HeadSessions(
        export_dir=export_dir, manifest=manifest, providers=tuple(sessions["geometry"].providers), **sessions
    )
    log.info(
        "ONNX heads %s loaded (checkpoint %s, providers %s, %d intra-op threads)",
        export_dir,
        heads.checkpoint_hash[:12],
        heads.providers,
        options.intra_op_num_threads,
    )
    return heads
