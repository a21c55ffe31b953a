"""Procedural solid textures evaluated at surface points in each primitive's LOCAL frame.

A solid (3D) texture needs no UV parameterisation, works on every primitive alike and moves with
the object because it is a function of local coordinates only.  Patterns: ``checker`` (3D cells),
``stripes`` (slabs along an axis) and ``noise`` (two octaves of value noise), each mixing two
colours, plus a fine value-noise grain on everything so that no surface is textureless.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PATTERNS = ("checker", "stripes", "noise")


@dataclass(frozen=True)
class Texture:
    """pattern: one of PATTERNS; colors: two RGB albedos in [0, 1]; scale: cell size (m);
    axis: unit stripe direction (local frame); grain: amplitude of the fine noise; seed: hash
    seed of the noise lattice."""

    pattern: str
    color_a: tuple[float, float, float]
    color_b: tuple[float, float, float]
    scale: float
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    grain: float = 0.15
    seed: int = 0

    def to_dict(self) -> dict:
        return {
            "pattern": self.pattern,
            "color_a": list(self.color_a),
            "color_b": list(self.color_b),
            "scale": self.scale,
            "axis": list(self.axis),
            "grain": self.grain,
            "seed": self.seed,
        }

    @staticmethod
    def from_dict(d: dict) -> Texture:
        return Texture(
            d["pattern"],
            tuple(d["color_a"]),
            tuple(d["color_b"]),
            float(d["scale"]),
            tuple(d["axis"]),
            float(d["grain"]),
            int(d["seed"]),
        )


_PRIMES = (np.uint32(0x8DA6B343), np.uint32(0xD8163841), np.uint32(0xCB1AB31F))


def _mix01(h: np.ndarray) -> np.ndarray:
    """Finalise a uint32 lattice hash -> pseudo-random values in [0, 1), float32."""
    h = h ^ (h >> np.uint32(13))
    h *= np.uint32(0x5BD1E995)
    h ^= h >> np.uint32(15)
    return (h >> np.uint32(8)).astype(np.float32) * np.float32(1.0 / (1 << 24))


def value_noise(p: np.ndarray, seed: int) -> np.ndarray:
    """Trilinearly interpolated lattice noise with smoothstep fade.  p (N, 3) -> (N,) in [0, 1).
    The corner hash is mix((i*P0) ^ (j*P1) ^ (k*P2) ^ seed) on uint32 lattice coordinates."""
    base = np.floor(p)
    f = (p - base).astype(np.float32)
    f = f * f * (3.0 - 2.0 * f)
    b = base.astype(np.int64).astype(np.uint32)  # wraps negative coordinates (a fixed bijection)
    # per-axis products for the two lattice planes of each cell, shared by the 8 corners
    axis_h = [[(b[:, a] + np.uint32(d)) * _PRIMES[a] for d in (0, 1)] for a in range(3)]
    axis_w = [[1.0 - f[:, a], f[:, a]] for a in range(3)]
    seed_h = np.uint32(seed & 0xFFFFFFFF)
    out = np.zeros(len(p), dtype=np.float32)
    for dx in (0, 1):
        for dy in (0, 1):
            hxy = axis_h[0][dx] ^ axis_h[1][dy] ^ seed_h
            wxy = axis_w[0][dx] * axis_w[1][dy]
            for dz in (0, 1):
                out += wxy * axis_w[2][dz] * _mix01(hxy ^ axis_h[2][dz])
    return out


def albedo(tex: Texture, p: np.ndarray) -> np.ndarray:
    """Albedo (N, 3) in [0, 1] of texture ``tex`` at local surface points p (N, 3)."""
    q = p / tex.scale
    if tex.pattern == "checker":
        mix = (np.floor(q).astype(np.int64).sum(axis=1) & 1).astype(np.float32)
    elif tex.pattern == "stripes":
        mix = (np.floor(q @ np.asarray(tex.axis)).astype(np.int64) & 1).astype(np.float32)
    elif tex.pattern == "noise":
        n = 0.65 * value_noise(q, tex.seed) + 0.35 * value_noise(2.0 * q, tex.seed + 1)
        mix = np.clip((n - 0.5) * 2.5 + 0.5, 0.0, 1.0)
    else:
        raise ValueError(f"unknown texture pattern {tex.pattern!r}")
    a = np.asarray(tex.color_a, dtype=np.float32)
    b = np.asarray(tex.color_b, dtype=np.float32)
    col = a * (1.0 - mix[:, None]) + b * mix[:, None]
    if tex.grain > 0:
        g = value_noise(q * 6.0, tex.seed + 7)
        col = col * (1.0 - tex.grain + 2.0 * tex.grain * g[:, None])
    return np.clip(col, 0.0, 1.0)
