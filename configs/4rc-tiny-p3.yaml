# Phase 3 of the released-design recipe: phase 2 (configs/4rc-tiny-p2.yaml, its final weights)
# continued with per-module gradient clipping (optim.clip: per_module).  At the end of phase 2 the
# motion head's DPT had gradient norms of ~7.6x10^4 against ~5 for the encoder and ~600 for the
# camera decoder, so the global clip to 1.0 shrank every other module's step by the DPT's spikes.
# Run:  fourrc train --config configs/4rc-tiny-p3.yaml --resume
name: 4rc-tiny-p3
preset: 4rc-tiny
seed: 14
steps: 400
threads: 2
run_dir: ~/.cache/fourrc/runs
log_every: 10
checkpoint_every: 100
init_from: ~/.cache/fourrc/runs/4rc-tiny-p2/final
default_resolution: 112
camera_encoder: false
batch_size: 16
workers: 1
eval_every: 300
eval_seeds: 0-3
data:
  frames: [2, 4]
  stride: [1, 5]
  long_side: [42, 84]
  aspect: [0.5, 2.0]
  min_short_side: 28
  object_speed: [1.0, 3.0]
  camera_speed: [1.0, 3.0]
  dynamic_p: 0.5
  dynamic_objects: 6
  dynamic_scale: [1.6, 2.4]
loss:
  cam: 5.0
  motion: 5.0
  motion_grad: 5.0
  motion_split: true
  motion_epe: 5.0
  correspondence: 1.0
  cam_parts: [20.0, 5.0, 1.0]
optim:
  lr: 0.0003
  warmup_steps: 50
  min_lr_ratio: 0.05
  camera_lr_scale: 0.1
  clip: per_module
