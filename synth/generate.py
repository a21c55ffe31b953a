"""Procedural sampling of a dynamic scene (layout, textures, object and camera motion) and its
rendering into a :class:`~fourrc.synth.scene.Scene`.

All random numbers are drawn up front from ``numpy.random.default_rng(seed)`` in a fixed order
that does not depend on the options, so the static variants of a seed (``static_objects``,
``static_camera``), a different clip length, resolution or object count keep the same layout,
textures and starting poses.  Motion is a closed-form function of time (seconds), so a longer clip
of the same seed extends a shorter one frame for frame.

There is no physics: objects move on independent Lissajous paths and may pass through one
another (measured: a pair's bounding spheres overlap at some time in 35 of 60 seeds with 3
objects, 58 of 60 with 6).  The ground truth stays exact and self-consistent (the first surface
along each ray is rendered, and the points of a buried surface are marked occluded); unlike
Kubric MOVi, such contacts are not resolved.  Keeping the objects apart at these amplitudes
would need a sparser layout, i.e. a different scene distribution from the one the shipped model
was trained and evaluated on.
"""

from __future__ import annotations

import colorsys
import math
from dataclasses import dataclass, field

import numpy as np

from fourrc.synth import geometry
from fourrc.synth.raycast import Primitive, bounding_radius, render_frame
from fourrc.synth.texture import PATTERNS, Texture

MAX_OBJECTS = 6
ROOM_HALF = 14.0  # the room is [-14, 14]^2 x [0, 9] m
ROOM_HEIGHT = 9.0
GROUND, BACKGROUND = 0, 1  # object ids of the static floor and room; movable objects start at 2
NO_HIT = -1


@dataclass(frozen=True)
class Options:
    """Generation options (the ``**options`` of :func:`generate_scene`).

    num_objects: movable objects, 1..6 (None: sampled in 3..6); static_objects: no object moves
    (a fully static scene); static_camera: the camera stays at its first pose; fps: frame rate of
    ``times``; fov_range: range (deg) of the field of view across the longer image side;
    object_speed / camera_speed: multipliers of the angular rates of object and camera motion;
    object_scale: multiplier of every object's size (a resting object's height follows; 1 = the
    evaluation scenes, larger values make more of the image move);
    ambient: ambient light fraction of the Lambertian shading; floor_pattern: the floor's texture
    pattern, one of ``texture.PATTERNS`` (the evaluation and training scenes use ``checker``;
    ``scripts/correspondence_probe.py --floor`` compares others).
    """

    num_objects: int | None = None
    static_objects: bool = False
    static_camera: bool = False
    fps: float = 12.0
    fov_range: tuple[float, float] = (45.0, 75.0)
    object_speed: float = 1.0
    camera_speed: float = 1.0
    object_scale: float = 1.0
    ambient: float = 0.35
    floor_pattern: str = "checker"

    def __post_init__(self) -> None:
        if self.floor_pattern not in PATTERNS:
            raise ValueError(f"floor_pattern must be one of {PATTERNS}, got {self.floor_pattern!r}")
        if self.num_objects is not None and (
            not isinstance(self.num_objects, (int, np.integer)) or isinstance(self.num_objects, bool)
        ):
            raise ValueError(f"num_objects must be an integer or None, got {self.num_objects!r}")
        if not (math.isfinite(self.fps) and self.fps > 0 and math.isfinite(1.0 / self.fps)):
            raise ValueError(f"fps must be a finite number > 0, got {self.fps!r}")
        lo, hi = self.fov_range
        if not 0 < lo <= hi < 180:
            raise ValueError(f"fov_range must be (min, max) degrees with 0 < min <= max < 180, got {self.fov_range!r}")
        for name in ("object_speed", "camera_speed"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
        if not (math.isfinite(self.object_scale) and self.object_scale > 0):
            raise ValueError(f"object_scale must be a finite number > 0, got {self.object_scale!r}")
        if not 0 <= self.ambient <= 1:
            raise ValueError(f"ambient must be in [0, 1], got {self.ambient!r}")

    def to_dict(self) -> dict:
        return {
            "num_objects": self.num_objects,
            "static_objects": self.static_objects,
            "static_camera": self.static_camera,
            "fps": self.fps,
            "fov_range": list(self.fov_range),
            "object_speed": self.object_speed,
            "camera_speed": self.camera_speed,
            "object_scale": self.object_scale,
            "ambient": self.ambient,
            "floor_pattern": self.floor_pattern,
        }


def _color(rng: np.random.Generator, sat: tuple[float, float], val: tuple[float, float]) -> tuple[float, ...]:
    h = rng.uniform(0.0, 1.0)
    s = rng.uniform(*sat)
    v = rng.uniform(*val)
    return tuple(float(c) for c in colorsys.hsv_to_rgb(h, s, v))


def _texture(rng: np.random.Generator, scale: tuple[float, float], sat=(0.4, 0.95), val=(0.35, 1.0)) -> Texture:
    pattern = PATTERNS[int(rng.integers(len(PATTERNS)))]
    a = _color(rng, sat, val)
    b = _color(rng, sat, val)
    axis = rng.normal(size=3)
    axis = axis / np.linalg.norm(axis)
    return Texture(
        pattern=pattern,
        color_a=a,
        color_b=b,
        scale=float(rng.uniform(*scale)),
        axis=tuple(float(x) for x in axis),
        grain=float(rng.uniform(0.08, 0.2)),
        seed=int(rng.integers(0, 2**31 - 1)),
    )


@dataclass
class _ObjectMotion:
    """Closed-form rigid motion: position c + A sin(w t + phi); rotation exp(rate t axis) R0."""

    centre: np.ndarray  # (3,)
    amp: np.ndarray  # (3,)
    omega: np.ndarray  # (3,)
    phase: np.ndarray  # (3,)
    rot0: np.ndarray  # (3, 3)
    spin_axis: np.ndarray  # (3,) unit
    spin_rate: float  # rad/s

    def poses(self, times: np.ndarray, moving: bool, speed: float) -> np.ndarray:
        """times (T,) -> object-to-world poses (T, 4, 4)."""
        t = times if moving else np.zeros_like(times)
        pos = self.centre + self.amp * np.sin(self.omega * speed * t[:, None] + self.phase)
        rot = geometry.rotation_from_axis_angle(self.spin_axis * (self.spin_rate * speed * t)[:, None]) @ self.rot0
        return geometry.rigid(rot, pos)


@dataclass
class _CameraMotion:
    radius: float
    radius_amp: float
    radius_omega: float
    azimuth: float
    azimuth_rate: float
    height: float
    height_amp: float
    height_omega: float
    phase: np.ndarray  # (5,)
    target_amp: np.ndarray  # (3,)
    target_omega: float
    fov: float

    def extrinsics(self, times: np.ndarray, moving: bool, speed: float) -> np.ndarray:
        """times (T,) -> world-to-camera extrinsics (T, 3, 4)."""
        t = (times if moving else np.zeros_like(times)) * speed
        p = self.phase
        rho = self.radius + self.radius_amp * np.sin(self.radius_omega * t + p[0])
        az = self.azimuth + self.azimuth_rate * t
        hgt = self.height + self.height_amp * np.sin(self.height_omega * t + p[1])
        eye = np.stack([rho * np.cos(az), rho * np.sin(az), hgt], axis=-1)
        jitter = self.target_amp * np.sin(self.target_omega * t[:, None] + p[2:5])
        target = np.array([0.0, 0.0, 0.6]) + jitter
        return geometry.look_at(eye, target)


@dataclass
class SceneLayout:
    """Everything sampled for a seed: primitives (ground, room, objects), their motions, the
    camera and the light.  ``poses``/``extrinsics`` evaluate the motion at any times."""

    primitives: list[Primitive]
    motions: list[_ObjectMotion | None]  # None: static ground / background
    moving: list[bool]  # per primitive
    camera: _CameraMotion
    light_dir: np.ndarray
    options: Options
    names: list[str] = field(default_factory=list)

    def poses(self, times: np.ndarray) -> np.ndarray:
        """times (T,) -> object-to-world poses (O, T, 4, 4)."""
        out = np.broadcast_to(np.eye(4), (len(self.primitives), len(times), 4, 4)).copy()
        for i, m in enumerate(self.motions):
            if m is not None:
                moving = self.moving[i] and not self.options.static_objects
                out[i] = m.poses(times, moving, self.options.object_speed)
        return out

    def extrinsics(self, times: np.ndarray) -> np.ndarray:
        return self.camera.extrinsics(times, not self.options.static_camera, self.options.camera_speed)


def sample_layout(seed: int, options: Options) -> SceneLayout:
    """Draw the layout of scene ``seed`` (independent of clip length and resolution)."""
    rng = np.random.default_rng(seed)
    floor_tex = Texture(
        options.floor_pattern,
        _color(rng, (0.05, 0.35), (0.45, 0.85)),
        _color(rng, (0.05, 0.35), (0.15, 0.5)),
        float(rng.uniform(0.6, 1.4)),
        grain=0.2,
        seed=int(rng.integers(0, 2**31 - 1)),
    )
    room_tex = _texture(rng, (0.8, 2.5), sat=(0.1, 0.5), val=(0.3, 0.9))
    prims = [
        Primitive("floor", (ROOM_HALF, ROOM_HALF, ROOM_HEIGHT), floor_tex),
        Primitive("room", (ROOM_HALF, ROOM_HALF, ROOM_HEIGHT), room_tex),
    ]
    names = ["ground", "background"]
    motions: list[_ObjectMotion | None] = [None, None]
    moving = [False, False]

    n_sampled = int(rng.integers(3, MAX_OBJECTS + 1))
    n_obj = n_sampled if options.num_objects is None else int(options.num_objects)
    if not 1 <= n_obj <= MAX_OBJECTS:
        raise ValueError(f"num_objects must be in 1..{MAX_OBJECTS}, got {n_obj}")
    sector0 = rng.uniform(0, 2 * np.pi)
    objects = []
    for k in range(MAX_OBJECTS):  # always draw all six so that the layout never depends on n_obj
        kind = ("sphere", "box", "cylinder")[int(rng.integers(3))]
        if kind == "sphere":
            size = (float(rng.uniform(0.35, 0.9)),)
        elif kind == "box":
            size = tuple(float(s) for s in rng.uniform(0.25, 0.8, size=3))
        else:
            size = (float(rng.uniform(0.25, 0.6)), float(rng.uniform(0.3, 0.8)))
        tex = _texture(rng, (0.1, 0.4))
        flying = bool(rng.uniform() < 0.4)
        ang = sector0 + 2 * np.pi * k / MAX_OBJECTS + rng.uniform(-0.3, 0.3)
        rad = rng.uniform(0.5, 1.8)
        amp_xy = rng.uniform(0.2, 1.0, size=2)
        omega = rng.uniform(0.6, 2.0, size=3)
        phase = rng.uniform(0, 2 * np.pi, size=3)
        spin_rate = float(rng.uniform(-2.0, 2.0))
        rand_axis = rng.normal(size=3)
        yaw0 = rng.uniform(0, 2 * np.pi)
        tilt = rng.normal(size=3)
        z_amp = rng.uniform(0.0, 0.5)
        z_lift = rng.uniform(0.1, 1.4)
        dynamic = bool(rng.uniform() < 0.85)
        objects.append(
            (
                kind,
                size,
                tex,
                flying,
                ang,
                rad,
                amp_xy,
                omega,
                phase,
                spin_rate,
                rand_axis,
                yaw0,
                tilt,
                z_amp,
                z_lift,
                dynamic,
            )
        )

    for k in range(n_obj):
        (
            kind,
            size,
            tex,
            flying,
            ang,
            rad,
            amp_xy,
            omega,
            phase,
            spin_rate,
            rand_axis,
            yaw0,
            tilt,
            z_amp,
            z_lift,
            dynamic,
        ) = objects[k]
        size = tuple(options.object_scale * s for s in size)  # after all draws: the layout is unchanged
        bound = bounding_radius(kind, np.asarray(size))
        if flying or kind == "sphere":
            axis = rand_axis / np.linalg.norm(rand_axis)
            rot0 = geometry.rotation_from_axis_angle(tilt)
        else:  # resting on the ground: upright, spinning about the vertical only
            axis = np.array([0.0, 0.0, 1.0])
            rot0 = geometry.rotation_from_axis_angle(np.array([0.0, 0.0, yaw0]))
        if flying:
            z0 = bound + z_amp + z_lift
            amp = np.array([amp_xy[0], amp_xy[1], z_amp])
        else:
            z0 = size[0] if kind == "sphere" else size[2] if kind == "box" else size[1]
            amp = np.array([amp_xy[0], amp_xy[1], 0.0])
        centre = np.array([rad * np.cos(ang), rad * np.sin(ang), z0])
        prims.append(Primitive(kind, size, tex))
        motions.append(_ObjectMotion(centre, amp, omega, phase, rot0, axis, spin_rate))
        moving.append(dynamic)
        names.append(f"{kind}{k}")
    if not any(moving[2:]):
        moving[2] = True  # at least one object moves unless static_objects is set

    camera = _CameraMotion(
        radius=float(rng.uniform(6.0, 9.0)),
        radius_amp=float(rng.uniform(0.0, 0.6)),
        radius_omega=float(rng.uniform(0.3, 1.0)),
        azimuth=float(rng.uniform(0, 2 * np.pi)),
        azimuth_rate=float(rng.choice([-1.0, 1.0]) * rng.uniform(0.15, 0.45)),
        height=float(rng.uniform(1.2, 4.0)),
        height_amp=float(rng.uniform(0.0, 0.5)),
        height_omega=float(rng.uniform(0.3, 1.0)),
        phase=rng.uniform(0, 2 * np.pi, size=5),
        target_amp=rng.uniform(0.0, 0.3, size=3),
        target_omega=float(rng.uniform(0.3, 1.0)),
        fov=float(rng.uniform(0.0, 1.0)),  # mapped into options.fov_range at render time
    )
    elev = rng.uniform(np.deg2rad(35), np.deg2rad(70))
    azim = rng.uniform(0, 2 * np.pi)
    light = np.array([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)])
    return SceneLayout(prims, motions, moving, camera, light, options, names)


def generate_scene(seed: int, frames: int, height: int, width: int, **options):
    """Render synthetic scene ``seed`` with ``frames`` frames at ``height`` x ``width`` in memory.

    options: see :class:`Options` (num_objects, static_objects, static_camera, fps, fov_range,
    object_speed, camera_speed, ambient).  Returns a :class:`~fourrc.synth.scene.Scene`.
    """
    from fourrc.synth.scene import Scene

    if frames < 1:
        raise ValueError("frames must be >= 1")
    if height < 8 or width < 8:
        raise ValueError("height and width must be >= 8")
    if "fov_range" in options:
        options["fov_range"] = tuple(float(x) for x in options["fov_range"])
    opts = Options(**options)  # TypeError on an unknown option
    layout = sample_layout(int(seed), opts)
    times = np.arange(frames, dtype=np.float64) / opts.fps
    poses = layout.poses(times)
    extrinsics = layout.extrinsics(times)
    lo, hi = opts.fov_range
    fov = lo + (hi - lo) * layout.camera.fov
    k = geometry.intrinsics_from_fov(fov, height, width)
    if height > width:  # the field of view spans the longer side
        k[0, 0] = k[1, 1] = 0.5 * height / np.tan(0.5 * np.deg2rad(fov))
    intrinsics = np.broadcast_to(k, (frames, 3, 3)).copy()

    rgb = np.empty((frames, height, width, 3), np.uint8)
    depth = np.empty((frames, height, width), np.float32)
    ids = np.empty((frames, height, width), np.int16)
    local = np.empty((frames, height, width, 3), np.float32)
    for f in range(frames):
        rgb[f], depth[f], ids[f], local[f] = render_frame(
            layout.primitives,
            poses[:, f],
            intrinsics[f],
            extrinsics[f],
            height,
            width,
            layout.light_dir,
            ambient=opts.ambient,
        )
    meta = {
        "format": "fourrc.synth/1",
        "seed": int(seed),
        "fps": opts.fps,
        "options": opts.to_dict(),
        "names": layout.names,
        "moving": [bool(m and not opts.static_objects) for m in layout.moving],
        "fov_deg": fov,
        "light_dir": layout.light_dir.tolist(),
        "world": "synth",
    }
    return Scene(
        rgb=rgb,
        depth=depth,
        object_id=ids,
        local=local,
        poses=poses,
        intrinsics=intrinsics,
        extrinsics=extrinsics,
        times=times,
        primitives=layout.primitives,
        meta=meta,
    )
