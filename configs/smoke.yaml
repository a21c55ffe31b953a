# A seconds-long run for tests and smoke checks (tiny images, short clips).
name: smoke
preset: tiny
seed: 0
steps: 4
threads: 1
log_every: 1
checkpoint_every: 2
default_resolution: 56
data:
  frames: [2, 3]
  stride: [1, 5]
  long_side: [42, 56]
  aspect: [0.5, 2.0]
  min_short_side: 28
optim:
  warmup_steps: 2
