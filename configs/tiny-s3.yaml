# Stage 3 of 4 of the shipped `tiny` model (weights/fourrc-tiny): continues stage 2
# (configs/tiny-s2.yaml) with the camera loss's translation part x20 and quaternion part x5 (a
# 12 fps camera moves ~0.01-0.05 of the scene scale per frame, so the FoV dominated the plain
# L1) and object speeds drawn in [1, 4] x the evaluation scenes' (bigger displacements for the
# motion loss).  Ran as run `s3-speed` (init_from runs/s2-mot/final; weights/fourrc-tiny/
# stage3_*); this file differs only in name and init_from.
name: tiny-s3
preset: tiny
seed: 2
steps: 3000
threads: 1
run_dir: runs
log_every: 10
checkpoint_every: 250
init_from: runs/tiny-s2/final
default_resolution: 112
camera_encoder: false
position_signal: 0.0
data:
  frames:
  - 2
  - 8
  stride:
  - 1
  - 5
  long_side:
  - 84
  - 126
  aspect:
  - 0.5
  - 2.0
  min_short_side: 56
  base_fps: 12.0
  static_objects_p: 0.1
  static_camera_p: 0.1
  ref_view_strategy: saddle_balanced
  object_speed:
  - 1.0
  - 4.0
augment:
  blur_p: 0.2
  blur_sigma:
  - 0.1
  - 1.5
  jitter_p: 0.1
  brightness: 0.4
  contrast: 0.4
  saturation: 0.4
  hue: 0.1
  grayscale_p: 0.05
loss:
  alpha: 0.2
  depth: 1.0
  depth_grad: 1.0
  ray: 1.0
  cam: 5.0
  motion: 5.0
  motion_grad: 5.0
  sparse_motion_p: 0.8
  sparse_fraction:
  - 0.2
  - 0.3
  cam_parts:
  - 20.0
  - 5.0
  - 1.0
optim:
  lr: 0.0005
  weight_decay: 0.05
  betas:
  - 0.9
  - 0.95
  warmup_steps: 200
  min_lr_ratio: 0.05
  grad_clip: 1.0
