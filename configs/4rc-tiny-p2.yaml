# Phase 2 of the released-design default model: phase 1 (configs/4rc-tiny-p1.yaml, stopped at
# its step-600 checkpoint, where its held-out curves showed depth and rotation learning and
# motion flat) continued with the auxiliary correspondence loss (loss.correspondence: InfoNCE of
# the encoder's last-level patch tokens against the synth's exact patch matches), which teaches
# the cross-view matching that motion and cameras need; everything else as phase 1.
# Run:  fourrc train --config configs/4rc-tiny-p1.yaml --export ~/.cache/fourrc/runs/4rc-tiny-p1/final
#       fourrc train --config configs/4rc-tiny-p2.yaml --resume
name: 4rc-tiny-p2
preset: 4rc-tiny
seed: 12
steps: 1800
threads: 2
run_dir: ~/.cache/fourrc/runs
log_every: 10
checkpoint_every: 100
init_from: ~/.cache/fourrc/runs/4rc-tiny-p1/final
default_resolution: 112
camera_encoder: false
batch_size: 16
workers: 1
eval_every: 600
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
  warmup_steps: 100
  min_lr_ratio: 0.05
  camera_lr_scale: 0.1
