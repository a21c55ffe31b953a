# Phase 1 of the released-design default model (preset 4rc-tiny, issue 19's recipe): small, cheap
# clips in large batches, so a CPU hour sees ~10x the clips of the fourrc-design recipe
# (bench/train_throughput.py: 8 clips/s at batch 16 against 0.77 at batch 1).
# - Starts from the shipped fourrc-design weights where the two designs share parameters
#   (init_keys: shared: the encoder and the geometry head; the learned time token and the
#   official motion decoder start from the seeded init), with the camera decoder restarted.
# - Half the clips are dynamic-heavy (6 objects at 1.6-2.4x size: ~25 % moving pixels), objects
#   and camera up to 3x the evaluation scenes' speed, so the displacements are above the
#   geometry's error.
# - The motion loss weighs moving and static pixels apart (motion_split) and adds a plain EPE on
#   the moving ones (motion_epe), so confidence on static pixels cannot buy it off.
# - Held-out curves every 10 minutes of training (eval.jsonl); run dir outside the repository.
# Run:  fourrc train --config configs/4rc-tiny-p1.yaml --resume
name: 4rc-tiny-p1
preset: 4rc-tiny
seed: 11
steps: 1500
threads: 2
run_dir: ~/.cache/fourrc/runs
log_every: 10
checkpoint_every: 100
init_from: weights/fourrc-tiny
init_keys: shared
default_resolution: 112
camera_encoder: false
camera_reinit: true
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
  cam_parts: [20.0, 5.0, 1.0]
optim:
  lr: 0.0003
  warmup_steps: 100
  min_lr_ratio: 0.05
  camera_lr_scale: 0.1
