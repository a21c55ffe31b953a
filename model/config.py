"""``ModelConfig``: which preset and which 4RC parts a model has.  JSON-serialisable, no torch."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, fields

from .presets import Preset, get_preset


@dataclass(frozen=True)
class ModelConfig:
    """``preset``: a name in ``PRESETS``.  ``time_token``: the encoder has the 4RC time token
    (False = DA3's encoder exactly).  ``motion_head``: build the motion head.  ``camera_encoder``:
    build DA3's pose-conditioning camera encoder (None: the design's default, True for fourrc's
    first design, False for the released 4RC, which has none).  ``default_resolution``: long side
    the model was trained at (None: the design's, ``preprocess.spec_for``)."""

    preset: str
    time_token: bool = True
    motion_head: bool = True
    camera_encoder: bool | None = None
    default_resolution: int | None = None

    def __post_init__(self) -> None:
        arch = get_preset(self.preset)  # fail early on a typo
        if self.camera_encoder is None:
            object.__setattr__(self, "camera_encoder", not arch.released_design)
        if self.motion_head and not self.time_token:
            # The motion head is conditioned on the target frame's time token.
            raise ValueError("motion_head=True needs time_token=True")

    @property
    def arch(self) -> Preset:
        return get_preset(self.preset)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> ModelConfig:
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown ModelConfig fields: {sorted(unknown)}")
        return cls(**d)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_json(cls, s: str) -> ModelConfig:
        return cls.from_dict(json.loads(s))
