"""fourrc.synth: procedural dynamic scenes with exact 4D ground truth.

Why a pure-numpy ray caster against analytic primitives (spheres, boxes, cylinders, a floor and a
room) rather than a rasteriser or Blender/Kubric: it runs headless on any CPU with no system GL or
GPU dependency; a ray-primitive hit gives the exact surface point in the primitive's local frame
for every pixel for free, which *is* the dense motion ground truth (a rigid primitive's local point
maps to the world at any time through its pose); and it is bit-for-bit deterministic per seed.
Textures are solid procedural functions of local coordinates (so appearance moves with the object)
with Lambertian shading from one directional light so that geometry is visible.

API::

    from fourrc.synth import generate_scene, load
    scene = generate_scene(seed=0, frames=24, height=128, width=160)   # options: see Options
    scene.positions(src, tgt)        # (H, W, 3) world position at t_tgt of the points seen in src
    scene.visibility(src, tgt)       # (H, W) bool
    scene.tracks(src, pixels, targets)
    scene.in_camera_frame(0)         # world = camera 0 (the model's convention)
    scene.save(dir); load(dir)
"""

from fourrc.synth.generate import BACKGROUND, GROUND, NO_HIT, Options, generate_scene, sample_layout
from fourrc.synth.scene import Scene, load, read_video

__all__ = [
    "BACKGROUND",
    "GROUND",
    "NO_HIT",
    "Options",
    "Scene",
    "generate_scene",
    "load",
    "read_video",
    "sample_layout",
]
