# Motion-only phase of the released-design default model (issue 19, lever "supervision that
# cannot be dodged"): the encoder and the geometry head frozen at the shipped weights (init_keys:
# shared), only the motion head trains, on a confidence-free EPE split into moving and static
# pixels (loss.motion_epe, loss.motion_static_epe).  Why: in phases p1-p3 the confidence term
# drove the static pixels' confidence up without bound (motion-DPT gradient norms 10^4-10^5) and
# the motion head stayed at the zero-motion optimum; here nothing but the displacement is learnt,
# and a step costs the encoder's forward only.  The motion head restarts from its seeded init
# (reinit): at lr 1e-3 the shipped head's last hidden ReLU layer died within 10 steps
# (motion_live 0.59 -> 0, ΔP a constant); lr 3e-4 and a static-pixel weight of 0.2 kept a fresh
# head at motion_live ~0.7 over 80 probe steps.
# Run:  fourrc train --config configs/4rc-tiny-m1.yaml --resume
name: 4rc-tiny-m1
preset: 4rc-tiny
seed: 21
steps: 1800
threads: 2
run_dir: ~/.cache/fourrc/runs
log_every: 10
checkpoint_every: 100
init_from: weights/fourrc-tiny
init_keys: shared
reinit: motion_head
default_resolution: 112
camera_encoder: false
batch_size: 16
workers: 1
eval_every: 300
eval_seeds: 0-3
data:
  frames: [2, 4]
  stride: [1, 5]
  long_side: [56, 112]
  aspect: [0.5, 2.0]
  min_short_side: 42
  object_speed: [1.0, 3.0]
  camera_speed: [1.0, 2.0]
  dynamic_p: 0.7
  dynamic_objects: 6
  dynamic_scale: [1.6, 2.4]
loss:
  depth: 0.0
  depth_grad: 0.0
  ray: 0.0
  cam: 0.0
  motion: 0.0
  motion_grad: 0.0
  motion_epe: 1.0
  motion_static_epe: 0.2
optim:
  lr: 0.0003
  warmup_steps: 50
  min_lr_ratio: 0.05
  clip: per_module
  trainable: motion_head
