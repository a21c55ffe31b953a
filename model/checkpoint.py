"""Checkpoints: our format, the released 4RC's and DA3's any-view format.

**Ours** (``format: fourrc``): a directory with

- ``config.json``: ``{"format": "fourrc", "version": 1, "model": <ModelConfig dict>}``;
- ``model.safetensors``: the ``FourRC`` state dict (prefixes ``encoder.``, ``geometry_head.dpt.``,
  ``geometry_head.camera.``, ``camera_encoder.``, ``motion_head.``), fp32 or fp16.  Tensors that
  share storage (DualDPT's one aux LayerNorm) are stored once under their first name, as
  safetensors' ``save_model`` and DA3's files do.

**DA3** (any-view models ``da3-small|base|large|giant``): a directory with ``config.json``
``{"model_name": "da3-small"}`` and ``model.safetensors`` with ``model.``-prefixed keys
(``model.backbone.pretrained.*``, ``model.head.*``, ``model.cam_dec.*``, ``model.cam_enc.*``, and
for the giant ``model.gs_head.*``, which we do not build and skip).  The file holds only
``...output_conv2_aux.0.2.*`` of the shared aux LayerNorm; DualDPT's load hook fills the other
three names.  Such a model has no time token and no motion head: it answers geometry and refuses
motion (``MotionUnavailableError``).

**Released 4RC** (hub ids ``Luo-Yihang/4RC``, ``Luo-Yihang/4RC_geofinetune``; what
``Arc.save_pretrained`` writes): ``config.json`` with the ``Arc`` constructor arguments
(``motion_decoder_depth``, ``track_head_activation``, ...) and ``model.safetensors`` with the keys
``backbone.pretrained.*``, ``head.*``, ``cam_dec.*``, ``motion_decoder.*``, ``track_head.*``.  The
preset follows from the encoder's width and depth (``4rc-giant`` for the released weights,
``4rc-small`` for the same design at ViT-S width).  ``hf:OWNER/NAME[@REVISION]`` names a hub
repository: fetched with ``huggingface_hub`` when online, read from its cache when offline.

Key checking is strict otherwise: a missing, unexpected or mis-shaped key is a
:class:`CheckpointError` naming the keys.  Floating tensors are loaded into fp32 whatever their stored dtype.

``CheckpointInfo.hash``: sha256 (hex) over the weight file's tensors (name, dtype, shape and data
of each, by name; not the file's header) followed by the canonical JSON of ``{"format", "model"}``;
stable across loads, machines and re-saves of the same weights.
"""

from __future__ import annotations

import hashlib
import json
import logging
import struct
from dataclasses import dataclass, field
from pathlib import Path

import torch

from .config import ModelConfig
from .presets import DA3_NAMES

log = logging.getLogger("fourrc.model")

FORMAT = "fourrc"
VERSION = 1
CONFIG_FILE = "config.json"
WEIGHTS_FILE = "model.safetensors"

# DA3 key prefix -> ours.  Order matters only for readability (prefixes are disjoint).
DA3_PREFIXES: tuple[tuple[str, str], ...] = (
    ("model.backbone.pretrained.", "encoder."),
    ("model.head.", "geometry_head.dpt."),
    ("model.cam_dec.", "geometry_head.camera."),
    ("model.cam_enc.", "camera_encoder."),
)
DA3_SKIPPED = ("model.gs_head.",)  # the giant's 3DGS head: not part of 4RC

# Released 4RC (``Arc``) key prefix -> ours.
RELEASED_PREFIXES: tuple[tuple[str, str], ...] = (
    ("backbone.pretrained.", "encoder."),
    ("head.", "geometry_head.dpt."),
    ("cam_dec.", "geometry_head.camera."),
    ("motion_decoder.", "motion_head.decoder."),
    ("track_head.", "motion_head.dpt."),
)
# The ``Arc`` constructor arguments fourrc implements (the released values); another value is a
# network fourrc does not build.  ``freeze`` only matters for training.
RELEASED_CONFIG: dict[str, object] = {
    "motion_decoder_depth": 4,
    "motion_decoder_has_self_attention": True,
    "motion_decoder_has_cross_attention": True,
    "motion_decoder_use_adaln": True,
    "track_head_activation": "inv_log",
}
RELEASED_IGNORED = ("freeze", "reference_preset")
HF_PREFIX = "hf:"


class CheckpointError(ValueError):
    """A checkpoint that cannot be loaded (unknown format, wrong keys, unsupported model)."""


@dataclass
class CheckpointInfo:
    """What was loaded.  ``format``: "fourrc" | "4rc" (released layout) | "da3" | "random"; ``missing_parts``: 4RC parts the
    checkpoint lacks ("time_token", "motion_head", "camera_encoder"); ``trained``: False only for
    the seeded random fallback of ``load_default_model``."""

    hash: str
    format: str
    preset: str
    config: ModelConfig
    missing_parts: list[str] = field(default_factory=list)
    path: str | None = None
    trained: bool = True
    skipped_keys: list[str] = field(default_factory=list)


def missing_parts(config: ModelConfig) -> list[str]:
    parts = []
    if not config.time_token:
        parts.append("time_token")
    if not config.motion_head:
        parts.append("motion_head")
    if not config.camera_encoder and not config.arch.released_design:  # the released 4RC has none
        parts.append("camera_encoder")
    return parts


def _config_digest(fmt: str, config: ModelConfig) -> bytes:
    return json.dumps({"format": fmt, "model": config.to_dict()}, sort_keys=True, separators=(",", ":")).encode()


def _file_hash(weights: Path, fmt: str, config: ModelConfig) -> str:
    """The hash of a safetensors file's tensors, not of its bytes: a file holds a JSON header
    whose key order and ``__metadata__`` vary between writers (and between two saves of the same
    weights), so each tensor is hashed as ``name|dtype|shape|`` and its data, by name, followed by
    the config.  The same weights thus keep one hash, and with it their ONNX export and the
    videos encoded by them."""
    h = hashlib.sha256()
    with open(weights, "rb") as f:
        try:
            (size,) = struct.unpack("<Q", f.read(8))
            header = json.loads(f.read(size))
        except (struct.error, ValueError) as exc:
            raise CheckpointError(f"{weights}: not a safetensors file ({exc})") from exc
        base = 8 + size
        for name in sorted(k for k in header if k != "__metadata__"):
            entry = header[name]
            start, end = entry["data_offsets"]
            h.update(f"{name}|{entry['dtype']}|{tuple(entry['shape'])}|".encode())
            f.seek(base + start)
            remaining = end - start
            while remaining:
                chunk = f.read(min(remaining, 1 << 22))
                if not chunk:
                    raise CheckpointError(f"{weights}: truncated (tensor {name} ends past the file)")
                h.update(chunk)
                remaining -= len(chunk)
    h.update(_config_digest(fmt, config))
    return h.hexdigest()


def state_hash(model: torch.nn.Module, config: ModelConfig, fmt: str = "random") -> str:
    """Hash of an in-memory model (no weight file): names, dtypes, shapes and bytes of the
    de-duplicated state dict, then the config."""
    h = hashlib.sha256()
    for name, t in _dedup_state_dict(model.state_dict()).items():
        t = t.detach().to("cpu").contiguous()
        h.update(f"{name}|{t.dtype}|{tuple(t.shape)}|".encode())
        h.update(t.view(torch.uint8).numpy().tobytes() if t.numel() else b"")
    h.update(_config_digest(fmt, config))
    return h.hexdigest()


def _dedup_state_dict(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Drop later names of tensors sharing storage (keeps the first, e.g. ``output_conv2_aux.0.2``)."""
    seen: set[tuple[int, int, tuple[int, ...]]] = set()
    out = {}
    for k, v in sd.items():
        key = (
            (v.untyped_storage().data_ptr(), v.storage_offset(), tuple(v.shape))
            if v.device.type != "meta"
            else (id(v), 0, ())
        )
        if key in seen:
            continue
        seen.add(key)
        out[k] = v
    return out


def save_checkpoint(model, directory: str | Path, dtype: torch.dtype = torch.float32) -> CheckpointInfo:
    """Write ``model`` (a ``FourRC``) to ``directory`` in our format; floating tensors stored as
    ``dtype`` (fp32 or fp16).  Returns the info ``load_checkpoint`` will report (same hash)."""
    from safetensors.torch import save_file

    if dtype not in (torch.float32, torch.float16, torch.bfloat16):
        raise ValueError(f"unsupported storage dtype {dtype}")
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    config: ModelConfig = model.config
    tensors = {
        k: (v.detach().to("cpu", dtype if v.is_floating_point() else v.dtype)).contiguous()
        for k, v in _dedup_state_dict(model.state_dict()).items()
    }
    save_file(tensors, str(directory / WEIGHTS_FILE), metadata={"format": "pt", "fourrc_version": str(VERSION)})
    (directory / CONFIG_FILE).write_text(
        json.dumps({"format": FORMAT, "version": VERSION, "model": config.to_dict()}, indent=2, sort_keys=True) + "\n"
    )
    return CheckpointInfo(
        hash=_file_hash(directory / WEIGHTS_FILE, FORMAT, config),
        format=FORMAT,
        preset=config.preset,
        config=config,
        missing_parts=missing_parts(config),
        path=str(directory),
    )


def fetch_hub(spec: str) -> Path:
    """``hf:OWNER/NAME[@REVISION]`` -> the local snapshot folder with ``config.json`` and
    ``model.safetensors``: downloaded when the hub answers, else read from huggingface_hub's cache
    (``HF_HUB_CACHE``; ``HF_HUB_OFFLINE=1`` skips the network)."""
    try:
        from huggingface_hub import snapshot_download
    except ImportError as exc:  # pragma: no cover - a server install carries it
        raise CheckpointError(f"{spec}: needs huggingface_hub (pip install huggingface_hub)") from exc
    repo, _, revision = spec[len(HF_PREFIX) :].partition("@")
    if repo.count("/") != 1 or not all(repo.split("/")):
        raise CheckpointError(f"{spec}: expected hf:OWNER/NAME[@REVISION]")
    kwargs = dict(repo_id=repo, revision=revision or None, allow_patterns=[CONFIG_FILE, WEIGHTS_FILE])
    try:
        return Path(snapshot_download(**kwargs))
    except Exception as online:  # noqa: BLE001 - no network, hub down, offline mode: the cache may have it
        try:
            return Path(snapshot_download(**kwargs, local_files_only=True))
        except Exception:  # noqa: BLE001 - reported with the online failure, which says more
            raise CheckpointError(
                f"{spec}: not reachable and not in the huggingface_hub cache ({type(online).__name__}: {online}); "
                f"download it once (huggingface-cli download {repo} --local-dir DIR) and pass DIR"
            ) from None


def _resolve(path: str | Path) -> Path:
    if str(path).startswith(HF_PREFIX):
        path = fetch_hub(str(path))
    p = Path(path)
    if p.is_file():
        p = p.parent
    if not (p / CONFIG_FILE).is_file() or not (p / WEIGHTS_FILE).is_file():
        raise CheckpointError(f"{p}: a checkpoint is a directory with {CONFIG_FILE} and {WEIGHTS_FILE}")
    return p


def _short(keys: list[str], n: int = 8) -> str:
    keys = sorted(keys)
    more = f" ... (+{len(keys) - n} more)" if len(keys) > n else ""
    return ", ".join(keys[:n]) + more


def _load_strict(model: torch.nn.Module, sd: dict[str, torch.Tensor], where: str, name=lambda k: k) -> None:
    """``load_state_dict`` that reports missing, unexpected and mis-shaped keys by ``name(key)``
    (the checkpoint's own key names)."""
    own = model.state_dict()
    wrong = [
        f"{name(k)} {tuple(v.shape)} (model: {tuple(own[k].shape)})"
        for k, v in sd.items()
        if k in own and own[k].shape != v.shape
    ]
    if wrong:
        raise CheckpointError(
            f"{where}: weights do not match the model ({model.config.preset}): {len(wrong)} mis-shaped keys: {_short(wrong)}"
        )
    res = model.load_state_dict(sd, strict=False)
    problems = []
    if res.missing_keys:
        problems.append(f"{len(res.missing_keys)} missing keys: {_short([name(k) for k in res.missing_keys])}")
    if res.unexpected_keys:
        problems.append(f"{len(res.unexpected_keys)} unexpected keys: {_short([name(k) for k in res.unexpected_keys])}")
    if problems:
        raise CheckpointError(
            f"{where}: weights do not match the model ({model.config.preset}): " + "; ".join(problems)
        )


def _read_weights(weights: Path) -> dict[str, torch.Tensor]:
    from safetensors.torch import load_file

    sd = load_file(str(weights))
    # fp16/bf16-stored checkpoints (the shipped tiny one) load into fp32 parameters.
    return {k: (v.float() if v.is_floating_point() else v) for k, v in sd.items()}


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu"):
    """Load a checkpoint directory (ours, the released 4RC's or DA3's) or ``hf:OWNER/NAME`` ->
    ``(FourRC in eval mode, CheckpointInfo)``."""
    from .fourrc import FourRC

    root = _resolve(path)
    try:
        meta = json.loads((root / CONFIG_FILE).read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"{root / CONFIG_FILE}: not JSON ({exc})") from exc
    weights = root / WEIGHTS_FILE

    if meta.get("format") == FORMAT:
        if meta.get("version") != VERSION:
            raise CheckpointError(f"{root}: fourrc checkpoint version {meta.get('version')}, this code reads {VERSION}")
        try:
            config = ModelConfig.from_dict(meta["model"])
        except (KeyError, TypeError, ValueError) as exc:
            raise CheckpointError(f"{root}: bad model config: {exc}") from exc
        model = FourRC(config)
        _load_strict(model, _read_weights(weights), str(root))
        info = CheckpointInfo(
            hash=_file_hash(weights, FORMAT, config),
            format=FORMAT,
            preset=config.preset,
            config=config,
            missing_parts=missing_parts(config),
            path=str(root),
        )
    elif "model_name" in meta:
        model, info = _load_da3(root, meta["model_name"], weights)
    elif set(meta) & set(RELEASED_CONFIG) or _has_released_keys(weights):
        model, info = _load_released(root, meta, weights)
    else:
        raise CheckpointError(
            f"{root / CONFIG_FILE}: neither a fourrc checkpoint (format), a released 4RC one (Arc's config) "
            "nor a DA3 one (model_name)"
        )
    model.checkpoint_hash = info.hash
    return model.to(device).eval(), info


def rename_keys(sd: dict[str, torch.Tensor], prefixes, source: str, skip: tuple[str, ...] = ()):
    """Another layout's keys -> ours by prefix (``prefixes``: (theirs, ours) pairs).  Returns
    (converted, skipped keys); a key no prefix maps is an error naming it."""
    out, skipped, unknown = {}, [], []
    for k, v in sd.items():
        if k.startswith(skip):
            skipped.append(k)
            continue
        for src, dst in prefixes:
            if k.startswith(src):
                out[dst + k[len(src) :]] = v
                break
        else:
            unknown.append(k)
    if unknown:
        raise CheckpointError(
            f"{source} checkpoint has {len(unknown)} keys outside the network fourrc builds: {_short(unknown)}"
        )
    return out, skipped


def convert_da3_state_dict(sd: dict[str, torch.Tensor]) -> tuple[dict[str, torch.Tensor], list[str]]:
    """DA3 keys -> ours.  Returns (converted, skipped keys).  Unknown keys raise."""
    return rename_keys(sd, DA3_PREFIXES, "DA3", DA3_SKIPPED)


def _load_da3(root: Path, model_name: str, weights: Path):
    from .fourrc import FourRC

    if model_name not in DA3_NAMES:
        raise CheckpointError(
            f"{root}: DA3 model {model_name!r} is not supported; only the any-view models "
            f"{', '.join(sorted(DA3_NAMES))} share 4RC's encoder and geometry head"
        )
    sd, skipped = convert_da3_state_dict(_read_weights(weights))
    has_cam_enc = any(k.startswith("camera_encoder.") for k in sd)
    config = ModelConfig(preset=DA3_NAMES[model_name], time_token=False, motion_head=False, camera_encoder=has_cam_enc)
    model = FourRC(config)
    _load_strict(model, sd, str(root))
    parts = missing_parts(config)
    log.warning(
        "loaded DA3 checkpoint %s (%s): it has no 4RC %s; geometry works, motion queries are refused%s",
        root,
        model_name,
        " / ".join(parts),
        f" ({len(skipped)} gs_head keys skipped)" if skipped else "",
    )
    info = CheckpointInfo(
        hash=_file_hash(weights, "da3", config),
        format="da3",
        preset=config.preset,
        config=config,
        missing_parts=parts,
        path=str(root),
        skipped_keys=skipped,
    )
    return model, info


def _weight_keys(weights: Path) -> dict[str, tuple[int, ...]]:
    """Names and shapes in a safetensors file, read from its header (no tensor is loaded)."""
    from safetensors import safe_open

    with safe_open(str(weights), framework="pt") as f:
        return {k: tuple(f.get_slice(k).get_shape()) for k in f.keys()}


def _has_released_keys(weights: Path) -> bool:
    try:
        keys = _weight_keys(weights)
    except Exception:  # noqa: BLE001 - not a safetensors file: reported by the caller's error
        return False
    return any(k.startswith("backbone.pretrained.") for k in keys) and any(
        k.startswith("motion_decoder.") for k in keys
    )


def released_preset(keys: dict[str, tuple[int, ...]], where: str = "checkpoint") -> str:
    """The released-design preset of a released-layout state dict, from the encoder's width
    (``cls_token``) and depth (number of ``blocks``)."""
    from .presets import RELEASED_BY_SHAPE

    cls = keys.get("backbone.pretrained.cls_token")
    if cls is None or len(cls) != 3:
        raise CheckpointError(f"{where}: no backbone.pretrained.cls_token: not a released 4RC checkpoint")
    depth = 1 + max((int(k.split(".")[3]) for k in keys if k.startswith("backbone.pretrained.blocks.")), default=-1)
    preset = RELEASED_BY_SHAPE.get((int(cls[-1]), depth))
    if preset is None:
        known = ", ".join(f"{n} (width {c}, {d} blocks)" for (c, d), n in RELEASED_BY_SHAPE.items())
        raise CheckpointError(
            f"{where}: a released-layout encoder of width {cls[-1]} with {depth} blocks; fourrc builds {known}"
        )
    return preset


def convert_released_state_dict(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Released 4RC keys -> ours.  Unknown keys raise, naming them."""
    return rename_keys(sd, RELEASED_PREFIXES, "released 4RC")[0]


def released_key(key: str) -> str:
    """Our state-dict key -> the released checkpoint's name of it."""
    for src, dst in RELEASED_PREFIXES:
        if key.startswith(dst):
            return src + key[len(dst) :]
    return key


def _load_released(root: Path, meta: dict, weights: Path):
    from .fourrc import FourRC

    for key, value in RELEASED_CONFIG.items():
        if meta.get(key, value) != value:
            raise CheckpointError(
                f"{root / CONFIG_FILE}: {key}={meta[key]!r}; fourrc builds the released network ({key}={value!r})"
            )
    unknown = sorted(set(meta) - set(RELEASED_CONFIG) - set(RELEASED_IGNORED))
    if unknown:
        raise CheckpointError(f"{root / CONFIG_FILE}: unknown Arc config keys {unknown}")
    config = ModelConfig(preset=released_preset(_weight_keys(weights), str(root)), camera_encoder=False)
    model = FourRC(config)
    _load_strict(model, convert_released_state_dict(_read_weights(weights)), str(root), name=released_key)
    info = CheckpointInfo(
        hash=_file_hash(weights, "4rc", config),
        format="4rc",
        preset=config.preset,
        config=config,
        missing_parts=missing_parts(config),
        path=str(root),
    )
    return model, info


def save_released_checkpoint(model, directory: str | Path) -> CheckpointInfo:
    """Write a released-design ``FourRC`` in the released 4RC layout (``Arc.save_pretrained``'s:
    ``model.safetensors`` with ``Arc``'s key names, shared tensors once, fp32, and ``config.json``
    with its constructor arguments), which the official code and :func:`load_checkpoint` read."""
    from safetensors.torch import save_file

    if not model.preset.released_design or model.camera_encoder is not None:
        raise ValueError(
            f"only a released-design model without camera encoder has the released layout ({model.config.preset})"
        )
    tensors = {
        released_key(k): v.detach().to("cpu", torch.float32).contiguous()
        for k, v in _dedup_state_dict(model.state_dict()).items()
    }
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    save_file(tensors, str(directory / WEIGHTS_FILE), metadata={"format": "pt"})
    (directory / CONFIG_FILE).write_text(json.dumps({"freeze": "none", **RELEASED_CONFIG}, indent=2) + "\n")
    return load_checkpoint(directory)[1]
