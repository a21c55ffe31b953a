"""``TrainConfig``: everything a training run depends on, read from / written to YAML.

A run directory (``runs/<name>/`` by default) gets a copy of the config it ran with
(``config.yaml``), so a checkpoint is always reproducible from the files beside it.  Unknown keys
are errors (a typo must not silently fall back to a default).
"""

from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Any

# Scene seeds: training draws from [TRAIN_SEED_MIN, TRAIN_SEED_MAX), evaluation uses
# [0, EVAL_SEED_LIMIT).  The two ranges are disjoint by construction (fourrc eval refuses seeds
# >= EVAL_SEED_LIMIT), so no evaluation scene is ever a training scene.
TRAIN_SEED_MIN = 1_000_000
TRAIN_SEED_MAX = 2**31 - 1
EVAL_SEED_LIMIT = 1_000_000


@dataclass
class DataConfig:
    """Synthetic clips (``fourrc.synth``), generated on the fly and deterministic per (seed, step).

    ``frames``: [min, max] clip length N (inclusive; the paper uses [2, 18]).  ``stride``: [min,
    max] interval between sampled frames of the underlying 12 fps video (paper: 1-5).
    ``long_side``: [min, max] long image side, rounded to multiples of 14; ``aspect``: [min, max]
    of W/H, uniform (paper: [0.5, 2]).  ``min_short_side``: smallest short side (multiple of
    14).  ``static_objects_p`` / ``static_camera_p``: probability of a scene without moving objects
    / with a fixed camera (static data, as the paper mixes in static datasets).  ``object_speed``:
    [min, max] of the synth's object-speed multiplier, uniform per clip (1 = the evaluation
    scenes' speed; larger values give the motion loss displacements it can see above the
    geometry's error).  ``camera_speed``: the same for the camera's motion (its own stream too;
    larger values show the camera loss parallax well above a patch, which a model that has not yet
    learnt cross-view matching cannot resolve at the evaluation scenes' ~2 px per frame).
    ``dynamic_p``: share of clips that are *dynamic-heavy*: ``dynamic_objects`` movable objects
    scaled by ``dynamic_scale`` [min, max] (synth
    ``object_scale``), so that about a quarter of the pixels move (the evaluation scenes: ~8 %)
    and the motion loss sees displacements above the geometry's error.
    """

    frames: list[int] = field(default_factory=lambda: [2, 8])
    stride: list[int] = field(default_factory=lambda: [1, 5])
    long_side: list[int] = field(default_factory=lambda: [84, 126])
    aspect: list[float] = field(default_factory=lambda: [0.5, 2.0])
    min_short_side: int = 56
    base_fps: float = 12.0
    static_objects_p: float = 0.1
    static_camera_p: float = 0.1
    ref_view_strategy: str = "saddle_balanced"
    object_speed: list[float] = field(default_factory=lambda: [1.0, 1.0])
    camera_speed: list[float] = field(default_factory=lambda: [1.0, 1.0])
    dynamic_p: float = 0.0
    dynamic_objects: int = 6
    dynamic_scale: list[float] = field(default_factory=lambda: [1.6, 2.4])


@dataclass
class AugmentConfig:
    """Photometric augmentations of appendix A (one draw per clip, applied to all its frames)."""

    blur_p: float = 0.2
    blur_sigma: list[float] = field(default_factory=lambda: [0.1, 1.5])
    jitter_p: float = 0.1
    brightness: float = 0.4
    contrast: float = 0.4
    saturation: float = 0.4
    hue: float = 0.1
    grayscale_p: float = 0.05


# The weighted terms of the objective (LossConfig's weights of the same names), in the order the
# training log and its plots give them.
LOSS_TERMS = (
    "depth",
    "depth_grad",
    "ray",
    "cam",
    "motion",
    "motion_grad",
    "motion_epe",
    "motion_static_epe",
    "correspondence",
)


@dataclass
class LossConfig:
    """L = L_depth + L_ray + L_cam + L_motion (paper eq. 5), each with its weight.

    ``alpha``: weight of the -log Σ confidence regulariser (DUSt3R).  ``sparse_motion_p``: share of
    iterations with sparse motion supervision (paper 0.8); ``sparse_fraction``: [min, max] share of
    the query pixels with the largest displacement kept then (paper 0.2-0.3).  ``cam_parts``:
    weights of the translation, quaternion and FoV parts inside L_cam (``losses.camera_loss``).
    ``motion_split``: average the motion terms over the supervised moving pixels and the static
    ones separately and add the two means, so the few moving pixels of a clip weigh as much as
    all its static ones (the paper: one mean over all).  ``motion_epe``: weight of a plain mean
    EPE of ΔP over the moving pixels, without confidence (0 = none), which raising confidence on
    static pixels cannot lower; ``motion_static_epe`` the same over the static pixels.  Moving = GT
    ‖ΔP‖ above ``losses.MOVING_EPS`` at some target.
    ``correspondence``: weight of the auxiliary patch-matching loss on the encoder's tokens
    (``losses.correspondence_loss``, training only; 0 = none), ``correspondence_temperature`` its τ.
    """

    alpha: float = 0.2
    depth: float = 1.0
    depth_grad: float = 1.0
    ray: float = 1.0
    cam: float = 1.0
    motion: float = 1.0
    motion_grad: float = 1.0
    sparse_motion_p: float = 0.8
    sparse_fraction: list[float] = field(default_factory=lambda: [0.2, 0.3])
    cam_parts: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])
    motion_split: bool = False
    motion_epe: float = 0.0
    motion_static_epe: float = 0.0
    correspondence: float = 0.0
    correspondence_temperature: float = 0.1


@dataclass
class OptimConfig:
    """AdamW with linear warm-up then cosine decay to ``min_lr_ratio * lr``.  ``camera_lr_scale``:
    learning-rate multiplier of the camera decoder (``geometry_head.camera``), whose un-normalised
    input makes its ReLU trunk die at the encoder's rate (``forward.init_camera_decoder_from_data``).
    ``clip``: ``global`` (one gradient norm over all parameters, clipped to ``grad_clip``) or
    ``per_module`` (each module's own: the motion head's DPT was measured at norms ~10^4-10^5
    beside ~5 for the encoder, so a global clip shrinks every other module's step by as much).
    ``motion_lr_scale``: learning-rate multiplier of the motion head.  ``trainable``: comma-separated
    parameter-name prefixes that train (e.g. ``motion_head``); empty = every parameter.  A phase
    that freezes the encoder runs it without a graph (a motion-only phase then costs the encoder's
    forward and the motion head's forward and backward)."""

    lr: float = 3e-4
    weight_decay: float = 0.05
    betas: list[float] = field(default_factory=lambda: [0.9, 0.95])
    warmup_steps: int = 200
    min_lr_ratio: float = 0.05
    grad_clip: float = 1.0
    camera_lr_scale: float = 1.0
    motion_lr_scale: float = 1.0
    clip: str = "global"
    trainable: str = ""


@dataclass
class TrainConfig:
    """A run.  ``steps``: total optimiser steps (``batch_size`` clips each).  ``init_from``:
    optional checkpoint directory (ours) to start from instead of the seeded random init (used to
    continue a recipe with a new schedule).  ``default_resolution``: written into the exported
    ``ModelConfig`` (the long side the model is meant to run at).  ``camera_encoder``: build DA3's
    pose-conditioning camera encoder.  This recipe never trains it (no pose-conditioned clips), so
    the shipped model is built without it (False) rather than carrying 1.8M random parameters;
    ``init_from`` a checkpoint that has one simply drops it.
    ``position_signal``: scale of the sinusoidal table added to the encoder's position embedding at
    the start of the run (``forward.add_position_signal``; 0 = none).  ``camera_reinit``: restart the
    camera decoder from real camera tokens at the start of the run
    (``forward.init_camera_decoder_from_data``, on ``CAMERA_INIT_CLIPS`` clips of their own seed
    stream).  ``reinit``: comma-separated parameter-name prefixes (e.g. ``motion_head``) that
    ``init_from`` does not load: they start from the seeded init, to restart a module whose units
    died in an earlier run (the training log's ``motion_live`` / ``cam_live`` at 0).

    ``batch_size``: clips per optimiser step, of one shape (``data.sample_batch``; clip 0 is the
    batch-1 clip; the loss is their mean, the lr is not rescaled; 1 = the paper's per-GPU batch).
    ``amp``: bf16 autocast of the encoder and motion head (for CUDA; the DPT, the camera decoder
    and the losses stay fp32); it changes the numerics, so a resume keeps it, as ``batch_size``.
    Hardware, which changes how fast a step runs, not which clips it sees: ``device``: ``auto``
    (CUDA when available), ``cpu``, ``cuda[:N]``; ``workers``: processes that render the next
    steps' clips while this one trains (0: in the training process)."""

    name: str = "tiny"
    preset: str = "tiny"
    seed: int = 0
    steps: int = 2000
    threads: int = 1
    run_dir: str = "~/.cache/fourrc/runs"
    log_every: int = 10
    checkpoint_every: int = 100
    init_from: str | None = None
    default_resolution: int = 112
    camera_encoder: bool = False
    position_signal: float = 0.0
    camera_reinit: bool = False
    reinit: str = ""
    batch_size: int = 1
    device: str = "auto"
    amp: bool = False
    workers: int = 0
    init_keys: str = "all"
    eval_every: float = 0.0
    eval_seeds: str = "0-3"
    data: DataConfig = field(default_factory=DataConfig)
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    optim: OptimConfig = field(default_factory=OptimConfig)

    @property
    def directory(self) -> Path:
        return Path(self.run_dir).expanduser() / self.name

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        return _build(cls, d, "config")

    def to_yaml(self) -> str:
        import yaml

        return yaml.safe_dump(self.to_dict(), sort_keys=False)

    @classmethod
    def load(cls, path: str | Path) -> TrainConfig:
        import yaml

        try:
            d = yaml.safe_load(Path(path).read_text()) or {}
        except yaml.YAMLError as exc:
            raise ValueError(f"{path}: not valid YAML: {exc}") from None
        if not isinstance(d, dict):
            raise ValueError(f"{path}: a training config is a mapping")
        return cls.from_dict(d)

    def validate(self) -> None:
        from fourrc.model.presets import PRESETS

        if self.preset not in PRESETS:
            raise ValueError(f"preset must be one of {sorted(PRESETS)}; got {self.preset!r}")
        d = self.data
        if not 2 <= d.frames[0] <= d.frames[1]:
            raise ValueError("data.frames must be [min, max] with 2 <= min <= max (one query + >= 1 target)")
        if not 1 <= d.stride[0] <= d.stride[1]:
            raise ValueError("data.stride must be [min, max] with 1 <= min <= max")
        if not 28 <= d.long_side[0] <= d.long_side[1]:
            raise ValueError("data.long_side must be [min, max] with 28 <= min <= max")
        if not 0 < d.aspect[0] <= d.aspect[1]:
            raise ValueError("data.aspect must be [min, max] with 0 < min <= max")
        if not self.optim.camera_lr_scale > 0 or not self.optim.motion_lr_scale > 0:
            raise ValueError("optim.camera_lr_scale and optim.motion_lr_scale must be > 0")
        if self.steps < 1:
            raise ValueError("steps must be >= 1")
        if self.batch_size < 1:
            raise ValueError("batch_size must be >= 1")
        if self.init_keys not in ("all", "shared"):
            raise ValueError(f"init_keys must be all or shared; got {self.init_keys!r}")
        if self.reinit.strip() and not self.init_from:
            raise ValueError("reinit restarts modules of init_from; set init_from or leave reinit empty")
        if not self.eval_every >= 0:
            raise ValueError("eval_every must be >= 0 (seconds; 0 = no held-out evaluation)")
        if not 1 <= d.dynamic_objects <= 6 or not 0 < d.dynamic_scale[0] <= d.dynamic_scale[1]:
            raise ValueError(
                "data.dynamic_objects must be in 1..6 and data.dynamic_scale [min, max] with 0 < min <= max"
            )
        if self.workers < 0:
            raise ValueError("workers must be >= 0")
        if self.device != "auto" and not re.fullmatch(r"cpu|cuda(:\d+)?", self.device):
            raise ValueError(f"device must be auto, cpu or cuda[:N]; got {self.device!r}")
        a, loss, o = self.augment, self.loss, self.optim
        for name, value in (
            ("data.static_objects_p", d.static_objects_p),
            ("data.static_camera_p", d.static_camera_p),
            ("data.dynamic_p", d.dynamic_p),
            ("augment.blur_p", a.blur_p),
            ("augment.jitter_p", a.jitter_p),
            ("augment.grayscale_p", a.grayscale_p),
            ("loss.sparse_motion_p", loss.sparse_motion_p),
            ("optim.min_lr_ratio", o.min_lr_ratio),
        ):
            if not 0 <= value <= 1:
                raise ValueError(f"{name} must be in [0, 1]; got {value}")
        if not 0 < loss.sparse_fraction[0] <= loss.sparse_fraction[1] <= 1:
            raise ValueError("loss.sparse_fraction must be [min, max] with 0 < min <= max <= 1")
        if not 0 < a.blur_sigma[0] <= a.blur_sigma[1]:  # sigma 0 makes a NaN kernel
            raise ValueError("augment.blur_sigma must be [min, max] with 0 < min <= max")
        for name, (lo, hi) in (("data.object_speed", d.object_speed), ("data.camera_speed", d.camera_speed)):
            if not 0 <= lo <= hi:
                raise ValueError(f"{name} must be [min, max] with 0 <= min <= max")
        for name in ("alpha", *LOSS_TERMS):
            if not getattr(loss, name) >= 0:
                raise ValueError(f"loss.{name} must be >= 0")
        if not all(w >= 0 for w in loss.cam_parts):
            raise ValueError("loss.cam_parts must be >= 0")
        for name in ("brightness", "contrast", "saturation"):
            if not getattr(a, name) >= 0:
                raise ValueError(f"augment.{name} must be >= 0")
        if not 0 <= a.hue <= 0.5:
            raise ValueError("augment.hue must be in [0, 0.5] (a fraction of the hue circle)")
        if o.clip not in ("global", "per_module"):
            raise ValueError(f"optim.clip must be global or per_module; got {o.clip!r}")
        if not loss.correspondence_temperature > 0:
            raise ValueError("loss.correspondence_temperature must be > 0")
        if not o.lr > 0 or not o.grad_clip > 0:  # clip_grad_norm_ to 0 zeroes every gradient
            raise ValueError("optim.lr and optim.grad_clip must be > 0")
        if not o.weight_decay >= 0 or not all(0 <= b < 1 for b in o.betas) or o.warmup_steps < 0:
            raise ValueError("optim.weight_decay must be >= 0, optim.betas in [0, 1), optim.warmup_steps >= 0")
        for name in ("threads", "log_every", "checkpoint_every", "default_resolution"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1")
        if d.min_short_side < 1 or not d.base_fps > 0:
            raise ValueError("data.min_short_side must be >= 1 and data.base_fps > 0")


def _build(cls, d: Any, where: str):
    if not isinstance(d, dict):
        raise ValueError(f"{where}: expected a mapping, got {type(d).__name__}")
    known = {f.name: f for f in fields(cls)}
    unknown = set(d) - set(known)
    if unknown:
        raise ValueError(f"{where}: unknown keys {sorted(unknown)}")
    kwargs = {}
    for name, value in d.items():
        default = known[name].default_factory() if callable(known[name].default_factory) else known[name].default
        if is_dataclass(default):
            kwargs[name] = _build(type(default), value, f"{where}.{name}")
        elif isinstance(default, list):  # [min, max] ranges and fixed-length weights
            if not isinstance(value, list) or len(value) != len(default):
                raise ValueError(f"{where}.{name}: expected a list of {len(default)} numbers, got {value!r}")
            kwargs[name] = [_scalar(v, default[0], f"{where}.{name}") for v in value]
        elif default is None:  # optional paths
            if value is not None and not isinstance(value, str):
                raise ValueError(f"{where}.{name}: expected a string, got {value!r}")
            kwargs[name] = value
        else:
            kwargs[name] = _scalar(value, default, f"{where}.{name}")
    return cls(**kwargs)


def _scalar(value: Any, default: Any, where: str) -> Any:
    """``value`` as the type of ``default``: bools only from YAML booleans (the string "false"
    is truthy), integers only from integers, floats from numbers or numeric strings."""
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ValueError(f"{where}: expected true or false, got {value!r}")
        return value
    if isinstance(default, float):
        if isinstance(value, (str, int, float)) and not isinstance(value, bool):
            try:  # YAML 1.1 reads "3e-4" (no dot) as a string
                out = float(value)
            except ValueError:
                out = math.nan
            if math.isfinite(out):
                return out
        raise ValueError(f"{where}: expected a number, got {value!r}")
    if isinstance(default, int):
        if not isinstance(value, int) or isinstance(value, bool):
            raise ValueError(f"{where}: expected an integer, got {value!r}")
        return value
    if isinstance(default, str) and not isinstance(value, str):
        raise ValueError(f"{where}: expected a string, got {value!r}")
    return value
