"""Cross-view probe: how many samples does a model need to learn two-frame motion?

    python scripts/correspondence_probe.py [--task shift|orbit] [--model vit|cnn|cnn-patch|cnn-late]
        [--checkpoint weights/fourrc-tiny | --random] [--samples 6000] [--batch 16] [--lr 3e-4]
        [--pool 2048 | --pool 0] [--floor checker|stripes|noise] [--shift-first 0] [--camera-speed 2 5]
        [--flow-weight 0] [--global-rope da3|per-frame]

Camera pose needs cross-view correspondence, which DA3's global blocks must learn from the tokens'
content and absolute position alone (no RoPE positions there).  Two tasks, two models:

- ``--task shift``: frame 1 is an 84 x 112 window of a synthetic frame (``fourrc.synth``, held-out
  seeds), frame 2 the same window shifted by (dx, dy), uniform in [-28, 28] px (up to two
  patches); the target is (dx, dy) / 28.  The simplest such signal.
- ``--task orbit``: two consecutive 12 fps frames of a synthetic scene whose camera rates are
  multiplied by 2-5 (``camera_speed``; 1.4-11° of orbit; a distant point moves 0.1-1.8 patches
  at the synth's focal lengths of 73-135 px); the target is the second camera's centre x in the
  first camera's frame over its mean |x| (its sign is the orbit's direction).  The recipe's camera signal, on pairs.
- ``--model vit``: the encoder + camera decoder (translation outputs) of a checkpoint, the
  decoder at ``--camera-lr-scale`` of the lr as in the recipe; ``--model cnn``: a 4-block CNN
  on the two frames stacked as channels, from scratch (a control: is the cue learnable at all);
  ``cnn-patch``: a CNN whose first layer is a ViT-like 14 x 14 stride-14 conv on the two frames
  stacked (does patchifying hide it?); ``cnn-late``: the same CNN with its stem run on each frame
  apart, the frames meeting only after it (late fusion, as the ViT's frames meet only in its
  global blocks).

``--flow-weight W`` adds a dense target: each patch's image motion to the other frame (GT, in
patches, the mean over the patch's pixels), read out linearly from the last out layer's patch
tokens (vit) or by a 1x1 conv before the pooling (cnn-patch, cnn-late), weighted W; its L1 is
printed beside predicting no motion.  ``--global-rope per-frame`` gives the vit's global blocks
VGGT's RoPE positions (each patch its own) instead of DA3's (all at (1, 1)).

L1 on the target, AdamW, batch ``--batch``; predicting 0 scores 1.0.  Prints the training loss
and, for ``orbit``, the loss and the direction's sign accuracy on 64 held-out clips (the training
pool is ``--pool`` clips, or a fresh clip for every sample with ``--pool 0``; the held-out
figure is the one that says the model generalises, and it swings by about ±0.1 between
evaluations of a model that predicts one sign).

Measured 2026-12-15 (CPU, 2 threads), from the shipped weights; the vit figures with this
script's prototypes (same tasks and data):

- shift, vit: batch 1 at lr 3e-4 learns nothing in 600 samples, at lr 1e-4 reaches 0.77 after
  2400; batch 4 / 16 at lr 3e-4 reach 0.61 after 4400 / 0.53 after 6000 and still fall.
- orbit, cnn (``--lr 1e-3``): flat up to ~3200 samples, then breaks through: held-out 0.62 at
  4800, 0.45 at 6400, 0.29 with sign accuracy 1.00 at 11,200 (the prototype, without gradient
  clipping, broke through at ~8000 and reached 0.19 at 19,200).  The cue is learnable.
- orbit, vit, decoder output layers re-drawn (std 0.05 / √384) and ``--camera-lr-scale 1``:
  held-out 0.9-1.0 up to 20,000 samples, 0.85 at 24,000 (training loss 0.95), which the longer
  runs below show was a swing, not a start; without the re-draw, held-out ~1.0 over 4800 samples.  The
  re-draw is there because the shipped decoder passes almost no gradient: its translation output
  weights have decayed to ‖W‖ = 0.012, its pose varies by 6e-4 over a batch, and the encoder's
  gradient norm is ~1000x smaller than the decoder's.
- orbit, vit from the seeded random init (``--random --camera-lr-scale 1``, this script): held-out
  0.95, sign accuracy 0.53 after 17,600 samples; the depth-trained weights are not what slows it.
- orbit, vit, re-drawn and ``--camera-lr-scale 1`` as above, other settings: batch 4 (3600 steps,
  14,400 samples) held-out 1.02, sign accuracy 0.55; ``--lr 1e-3`` unstable, held-out 1.7 at
  19,200; VGGT's per-frame RoPE positions in the global blocks instead of DA3's constant ones
  (the prototype, patching ``AnyViewEncoder.positions``) held-out 0.98 at 17,600.

Measured 2026-12-15 later (this script; vit re-drawn 0.05 at ``--camera-lr-scale 1``, cnn* at
``--lr 1e-3``):

- vit, the default pool of 2048: held-out 0.88-1.11 (sign accuracy 0.34-0.62) at every
  evaluation from 1600 to 46,400 samples, while the training L1 fell to 0.90-0.94: past ~20
  passes over the pool it starts to memorise it, and it never generalises.
- vit, fresh clips (``--pool 0``): held-out 0.91-1.13 up to 17,600 samples; with the floor's
  checker (cells that image to about one patch) swapped for value noise (``--floor noise``),
  0.89-1.16 up to 24,000.  The periodic floor is not what stops it.
- controls, fresh clips: cnn held-out 0.56 (sign 0.89) at 8000 and 0.30 (0.97) at 12,800;
  cnn-patch 0.55 (0.88) at 8000 and 0.38 (0.94) at 12,800, as fast: patchifying at 14 px does
  not hide the cue; cnn-late 0.93-1.10 (sign 0.41-0.59) up to 27,200, then breaks through:
  0.69 (0.72) at 28,800, 0.53 (0.86) at 38,400, 0.47 (0.86) at 48,000.  What slows the ViT is
  late fusion: when each frame is embedded on its own, the sub-patch motion must first be
  written into every frame's features before anything can compare them; that took the CNN
  ~3.5x the samples of comparing the two frames' pixels, and DA3's frames meet later still
  (after alt_start blocks, through attention rather than aligned channels).
- vit, fresh clips after 9600 samples of the shift task (``--shift-first 9600``; shift L1 0.56
  at 4800, 0.32 at 9600: the ViT does learn whole-image shifts of up to two patches): orbit
  held-out 0.92-1.14 (sign 0.41-0.59) up to 32,000.  Knowing large shifts does not carry over
  to the orbit's sub-patch parallax: over the 64 held-out pairs the background's median image
  motion (from the GT depth and cameras) is 0.43 patch (10-90 % of pairs: 0.24-0.70).
- cnn-late, fresh clips at twice the motion (``--camera-speed 4 10``: background median 0.86
  patch, 10-90 % 0.48-1.39): flat up to 20,800, then 0.66 (0.72) at 22,400 and 0.60-0.78
  (0.67-0.81) from 24,000 to 32,000.  Doubling the motion brings the break-through forward only from
  ~28,000 to ~22,000 samples: late fusion, more than sub-patch motion, is what costs them.

Measured 2026-12-17 (this script, fresh clips, 2 threads; vit re-drawn 0.05 at
``--camera-lr-scale 1``, cnn-late at ``--lr 1e-3``; the held-out pairs' median patch flow is
0.30 patch):

- dense patch flow as a second target (``--flow-weight 5``): neither the vit (to 9600 samples)
  nor cnn-late (to 9600) learns it: held-out flow L1 0.199-0.210 against 0.200 for predicting no
  motion, and the camera's held-out L1 stays 0.92-1.04 (vit) and 0.92-1.07 (cnn-late).  A dense
  target does not shortcut the search for correspondence.
- vit with VGGT's per-frame RoPE positions in its global blocks (``--global-rope per-frame``),
  which lets attention find the same place in the other view: held-out 0.91-1.48, sign accuracy
  0.41 or 0.59 (one sign) at 21 of the 22 evaluations to 35,200 samples and 0.56 once, past
  where cnn-late broke through (~28,000).  The positions are not what the ViT lacks either.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch
import torch.nn as nn

from fourrc.model import FourRC, ModelConfig, load_checkpoint
from fourrc.model.preprocess import normalize
from fourrc.synth import generate_scene
from fourrc.synth import geometry as synth_geometry
from fourrc.train.data import normalize_images
from fourrc.train.forward import init_for_training
from fourrc.train.targets import rebase_extrinsics

MAX_SHIFT = 28
H, W = 84, 112
HELD_OUT = 64


def shift_pool(n: int = 64) -> list[torch.Tensor]:
    """Synthetic frames with a MAX_SHIFT margin, (3, H + 56, W + 56) in [0, 1]."""
    pool = [generate_scene(100_000 + s, 1, H + 2 * MAX_SHIFT, W + 2 * MAX_SHIFT).rgb[0] for s in range(n)]
    return [torch.from_numpy(p).permute(2, 0, 1).float() / 255.0 for p in pool]


def shift_batch(pool: list[torch.Tensor], rng: np.random.Generator, batch: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, 2, 3, H, W) ImageNet-normalised pairs and (B, 2) targets (dx, dy) / MAX_SHIFT."""
    clips, target = [], []
    for _ in range(batch):
        img = pool[rng.integers(len(pool))]
        dx, dy = rng.integers(-MAX_SHIFT, MAX_SHIFT + 1, size=2)
        a = img[:, MAX_SHIFT : MAX_SHIFT + H, MAX_SHIFT : MAX_SHIFT + W]
        b = img[:, MAX_SHIFT + dy : MAX_SHIFT + dy + H, MAX_SHIFT + dx : MAX_SHIFT + dx + W]
        clips.append(normalize_images(torch.stack([a, b])))
        target.append([dx / MAX_SHIFT, dy / MAX_SHIFT])
    return torch.stack(clips), torch.tensor(target)


ORBIT_SEED = 200_000  # training pool and held-out clips; fresh clips (--pool 0) from FRESH_SEED on
FRESH_SEED = 300_000


def patch_flow(sc, patch: int = 14) -> torch.Tensor:
    """(2, h, w, 2) image motion in patches of the points each frame of a two-frame scene sees to
    where the other frame sees them (u, v; mean over the patch's pixels; NaN where none lands)."""
    out = []
    for src, tgt in ((0, 1), (1, 0)):
        world = sc.positions(src, tgt, dtype=np.float64).reshape(-1, 3)
        cam = synth_geometry.transform_points(sc.extrinsics[tgt], world)
        with np.errstate(invalid="ignore"):
            uv = synth_geometry.project(cam, sc.intrinsics[tgt])
        v, u = np.mgrid[0 : sc.height, 0 : sc.width]
        flow = (uv - np.stack([u.ravel(), v.ravel()], -1)) / patch
        flow[~(cam[:, 2] > 0)] = np.nan
        f = flow.reshape(sc.height // patch, patch, sc.width // patch, patch, 2)
        out.append(np.nanmean(f, axis=(1, 3)))
    return torch.from_numpy(np.stack(out)).float()


def orbit_pool(
    n: int,
    rng: np.random.Generator,
    speed=(2.0, 5.0),
    first_seed: int = ORBIT_SEED,
    floor: str = "checker",
    with_flow: bool = True,
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
    """(n, 2, 3, H, W) pairs of consecutive 12 fps frames, (n, 1) targets: the second camera's
    centre x in the first camera's frame (synth metres; scaled by the caller), and (n, 2, h, w, 2)
    patch flow (``patch_flow``; None without ``with_flow``: ~6 ms a clip)."""
    clips, target, flows = [], [], []
    for s in range(n):
        sc = generate_scene(first_seed + s, 2, H, W, camera_speed=float(rng.uniform(*speed)), floor_pattern=floor)
        E = rebase_extrinsics(torch.from_numpy(sc.extrinsics).double(), 0)
        R, t = E[1, :3, :3], E[1, :3, 3]
        target.append([float((-(R.T @ t))[0])])
        clips.append(torch.from_numpy(normalize(sc.rgb)))
        if with_flow:
            flows.append(patch_flow(sc))
    return torch.stack(clips), torch.tensor(target), torch.stack(flows) if with_flow else None


def flows_norm_median(flow: torch.Tensor) -> float:
    """Median length of the defined patch flows (in patches)."""
    n = flow.norm(dim=-1)
    return float(n[torch.isfinite(n)].median())


class PairCNN(nn.Module):
    """Control model: 4 conv blocks (conv 3x3, GroupNorm, ReLU, max-pool) on the two frames stacked
    as 6 channels, global average pool, linear.  (B, 2, 3, H, W) -> (B, outputs)."""

    def __init__(self, outputs: int) -> None:
        super().__init__()

        def block(i: int, o: int) -> nn.Module:
            return nn.Sequential(nn.Conv2d(i, o, 3, padding=1), nn.GroupNorm(8, o), nn.ReLU(), nn.MaxPool2d(2))

        self.net = nn.Sequential(
            block(6, 32),
            block(32, 64),
            block(64, 128),
            block(128, 128),
            nn.AdaptiveAvgPool2d(1),
            nn.Flatten(),
            nn.Linear(128, outputs),
        )

    def forward(self, pairs: torch.Tensor) -> torch.Tensor:
        return self.net(pairs.flatten(1, 2))


class PatchPairCNN(nn.Module):
    """Control on the ViT's 6 x 8 patch grid: a stem (14 x 14 stride-14 conv, GroupNorm, ReLU, one
    3x3 conv block), then two 3x3 conv blocks, global average pool, linear.  ``--model
    cnn-patch``: the stem sees the two frames stacked (early fusion); ``--model cnn-late``: it runs
    on each frame apart and the head sees their features concatenated (late fusion, as the ViT's
    frames only meet in its global blocks).  (B, 2, 3, H, W) -> (B, outputs)."""

    def __init__(self, outputs: int, late: bool, width: int = 128, flow: bool = False) -> None:
        super().__init__()
        self.late = late

        def conv(i: int, o: int) -> nn.Module:
            return nn.Sequential(nn.Conv2d(i, o, 3, padding=1), nn.GroupNorm(8, o), nn.ReLU())

        stem_in = 3 if late else 6
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 14, stride=14), nn.GroupNorm(8, width), nn.ReLU(), conv(width, width)
        )
        self.trunk = nn.Sequential(conv(2 * width if late else width, width), conv(width, width))
        self.head = nn.Sequential(nn.AdaptiveAvgPool2d(1), nn.Flatten(), nn.Linear(width, outputs))
        # --flow-weight: both frames' patch flow, starting at predicting no motion
        self.flow = nn.Conv2d(width, 4, 1) if flow else None
        if self.flow is not None:
            nn.init.zeros_(self.flow.weight)
            nn.init.zeros_(self.flow.bias)

    def forward_with_flow(self, pairs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        B = pairs.shape[0]
        if self.late:
            f = self.stem(pairs.flatten(0, 1))
            f = self.trunk(f.reshape(B, 2 * f.shape[1], *f.shape[2:]))
        else:
            f = self.trunk(self.stem(pairs.flatten(1, 2)))
        if self.flow is None:
            return self.head(f), None
        flow = self.flow(f)  # (B, 4, h, w) -> (B, 2, h, w, 2)
        return self.head(f), flow.reshape(B, 2, 2, *flow.shape[2:]).permute(0, 1, 3, 4, 2)

    def forward(self, pairs: torch.Tensor) -> torch.Tensor:
        return self.forward_with_flow(pairs)[0]


class PairViT(nn.Module):
    """The checkpoint's encoder and camera decoder: (B, 2, 3, H, W) -> the first ``outputs``
    translation components of the second frame's pose encoding."""

    def __init__(self, model: FourRC, outputs: int, flow: bool = False) -> None:
        super().__init__()
        self.model, self.outputs = model, outputs
        # --flow-weight: a linear read-out of each patch's image motion from the last out layer
        self.flow = nn.Linear(2 * model.encoder.embed_dim, 2) if flow else None
        if self.flow is not None:  # starts at predicting no motion
            nn.init.zeros_(self.flow.weight)
            nn.init.zeros_(self.flow.bias)

    def forward_with_flow(self, pairs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        times = torch.tensor([[0.0, 1 / 12]]).expand(pairs.shape[0], 2)
        enc = self.model.encoder(pairs, times, None)
        pose = self.model.geometry_head.camera(enc.camera_token[:, 1])[:, : self.outputs]
        flow = self.flow(enc.patch_tokens[:, :, -1]) if self.flow is not None else None
        return pose, flow

    def forward(self, pairs: torch.Tensor) -> torch.Tensor:
        return self.forward_with_flow(pairs)[0]


def use_patch_positions_in_global_blocks(encoder) -> None:
    """VGGT's RoPE positions in the global blocks: every view's patches at their own (y+1, x+1),
    so that attention between views sees the tokens' relative position; DA3 puts every patch at
    (1, 1) there.  Patches this encoder instance only."""
    frame_wise = encoder.positions

    def positions(h: int, w: int, extra: int, device: torch.device) -> tuple[torch.Tensor, torch.Tensor]:
        local, _ = frame_wise(h, w, extra, device)
        return local, local

    encoder.positions = positions


def build(args: argparse.Namespace, outputs: int) -> tuple[nn.Module, torch.optim.Optimizer]:
    torch.manual_seed(0)
    if args.model.startswith("cnn"):
        net = (
            PairCNN(outputs)
            if args.model == "cnn"
            else PatchPairCNN(outputs, late=args.model == "cnn-late", flow=args.flow_weight > 0)
        )
        return net, torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=0.0)
    if args.random:
        model = FourRC(ModelConfig(preset="tiny", camera_encoder=False))
        init_for_training(model)
    else:
        model, _ = load_checkpoint(args.checkpoint)
    if args.global_rope == "per-frame":
        use_patch_positions_in_global_blocks(model.encoder)
    cam = model.geometry_head.camera
    if args.redraw_output:
        with torch.no_grad():
            for layer in (cam.fc_t, cam.fc_qvec):
                layer.weight.normal_(0.0, args.redraw_output / layer.in_features**0.5)
    head = [p for n, p in model.named_parameters() if n.startswith("geometry_head.camera.")]
    rest = [p for n, p in model.named_parameters() if not n.startswith("geometry_head.camera.")]
    groups = [{"params": rest}, {"params": head, "lr": args.lr * args.camera_lr_scale}]
    net = PairViT(model, outputs, flow=args.flow_weight > 0)
    if net.flow is not None:
        groups.append({"params": list(net.flow.parameters())})
    return net, torch.optim.AdamW(groups, lr=args.lr, weight_decay=0.0)


def train_step(
    net: nn.Module,
    opt: torch.optim.Optimizer,
    x: torch.Tensor,
    y: torch.Tensor,
    flow: torch.Tensor | None = None,
    flow_weight: float = 0.0,
) -> tuple[float, float]:
    """One AdamW step of L1 on the first ``y.shape[1]`` outputs (clipped at grad norm 1), plus
    ``flow_weight`` x the L1 of the patch flow where it is defined.  Returns (L1, flow L1)."""
    if flow is not None and flow_weight > 0:
        pred, flow_pred = net.forward_with_flow(x)
        ok = torch.isfinite(flow)
        flow_loss = (flow_pred - flow.nan_to_num()).abs()[ok].mean()
    else:
        pred, flow_loss = net(x), torch.zeros(())
    loss = (pred[:, : y.shape[1]] - y).abs().sum(-1).mean()
    opt.zero_grad(set_to_none=True)
    (loss + flow_weight * flow_loss).backward()
    torch.nn.utils.clip_grad_norm_(net.parameters(), 1.0)
    opt.step()
    return loss.item(), flow_loss.item()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", choices=("shift", "orbit"), default="shift")
    ap.add_argument("--model", choices=("vit", "cnn", "cnn-patch", "cnn-late"), default="vit")
    ap.add_argument("--checkpoint", default="weights/fourrc-tiny")
    ap.add_argument("--random", action="store_true", help="vit: start from the seeded random init instead")
    ap.add_argument("--samples", type=int, default=6000)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--lr", type=float, default=3e-4, help="learning rate (the cnn control used 1e-3)")
    ap.add_argument("--camera-lr-scale", type=float, default=0.1)
    ap.add_argument(
        "--redraw-output",
        type=float,
        default=0.0,
        help="vit: re-draw the decoder's translation and rotation output weights with this std x 1/sqrt(fan-in)",
    )
    ap.add_argument(
        "--pool",
        type=int,
        default=2048,
        help="orbit: training clips; 0 = a fresh clip for every sample (no clip seen twice)",
    )
    ap.add_argument(
        "--floor",
        choices=("checker", "stripes", "noise"),
        default="checker",
        help="orbit: the floor's texture (the synth's floor_pattern; checker as in the evaluation scenes)",
    )
    ap.add_argument(
        "--camera-speed",
        type=float,
        nargs=2,
        default=(2.0, 5.0),
        metavar=("LO", "HI"),
        help="orbit: range of the synth's camera_speed (2 5: 1.4-11 degrees of orbit per pair)",
    )
    ap.add_argument(
        "--shift-first",
        type=int,
        default=0,
        help="orbit: train this many samples of the shift task first (a curriculum)",
    )
    ap.add_argument(
        "--flow-weight",
        type=float,
        default=0.0,
        help="orbit (vit, cnn-patch, cnn-late): also regress each patch's image motion (GT, in patches) with this weight",
    )
    ap.add_argument(
        "--global-rope",
        choices=("da3", "per-frame"),
        default="da3",
        help="vit: RoPE positions in the global blocks: DA3's (every patch at (1, 1)) or VGGT's (each patch's own)",
    )
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    if args.flow_weight and (args.task != "orbit" or args.model == "cnn"):
        ap.error("--flow-weight needs --task orbit and a model with a patch grid (vit, cnn-patch, cnn-late)")
    if args.global_rope != "da3" and args.model != "vit":
        ap.error("--global-rope changes the vit's encoder; the cnn models have none")
    torch.set_num_threads(args.threads)
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()

    if args.task == "shift":
        pool = shift_pool()
        net, opt = build(args, 2)
    else:
        # --pool 0: the target's normaliser comes from the 64 held-out clips instead
        # (the pool's clips are seeds ORBIT_SEED.., the held-out ones the next HELD_OUT seeds)
        pairs, target, flows = (
            orbit_pool(args.pool, rng, args.camera_speed, floor=args.floor, with_flow=args.flow_weight > 0)
            if args.pool
            else (None, None, None)
        )
        held_pairs, held_target, held_flow = orbit_pool(
            HELD_OUT, rng, args.camera_speed, ORBIT_SEED + args.pool, args.floor
        )
        scale = target.abs().mean() if args.pool else held_target.abs().mean()
        target = target / scale if args.pool else None
        held_target = held_target / scale
        print(f"held-out patch flow: median |flow| {flows_norm_median(held_flow):.2f} patch", flush=True)
        net, opt = build(args, 2 if args.shift_first else 1)
        print(f"orbit pool: {args.pool} + {HELD_OUT} held-out clips in {time.perf_counter() - t0:.0f} s", flush=True)
    net.train()

    if args.task == "orbit" and args.shift_first:  # curriculum: the shift task's first, both outputs
        pool, shift_losses = shift_pool(), []
        shift_every = max(1, 1600 // args.batch)
        for step in range(1, args.shift_first // args.batch + 1):
            shift_losses.append(train_step(net, opt, *shift_batch(pool, rng, args.batch))[0])
            if step % shift_every == 0:
                print(
                    f"shift samples {step * args.batch:6d} | L1 {np.mean(shift_losses[-shift_every:]):.3f} "
                    f"(predicting 0: 1.0) | {time.perf_counter() - t0:.0f} s",
                    flush=True,
                )

    losses, flow_losses = [], []
    steps = max(1, args.samples // args.batch)
    every = max(1, 400 // args.batch) if args.task == "shift" else max(1, 1600 // args.batch)
    for step in range(1, steps + 1):
        if args.task == "shift":
            x, y = shift_batch(pool, rng, args.batch)
            f = None
        elif args.pool:
            idx = torch.from_numpy(rng.integers(len(pairs), size=args.batch))
            x, y, f = pairs[idx], target[idx], flows[idx] if flows is not None else None
        else:
            x, y, f = orbit_pool(
                args.batch,
                rng,
                args.camera_speed,
                FRESH_SEED + (step - 1) * args.batch,
                args.floor,
                with_flow=args.flow_weight > 0,
            )
            y = y / scale
        loss, flow_loss = train_step(net, opt, x, y, f, args.flow_weight)
        losses.append(loss)
        flow_losses.append(flow_loss)
        if step % every == 0 or step == steps:
            line = f"samples {step * args.batch:6d} | L1 {np.mean(losses[-every:]):.3f} (predicting 0: 1.0)"
            if args.flow_weight:
                line += f" | flow L1 {np.mean(flow_losses[-every:]):.3f}"
            if args.task == "orbit":
                net.eval()
                with torch.no_grad():
                    outs = [
                        net.forward_with_flow(held_pairs[a : a + 16])
                        if args.flow_weight
                        else (net(held_pairs[a : a + 16]), None)
                        for a in range(0, HELD_OUT, 16)
                    ]
                net.train()
                pred = torch.cat([o[0][:, :1] for o in outs])
                if args.flow_weight:
                    fp, ok = torch.cat([o[1] for o in outs]), torch.isfinite(held_flow)
                    line += (
                        f" | held-out flow L1 {(fp - held_flow.nan_to_num()).abs()[ok].mean():.3f}"
                        f" (predicting 0: {held_flow[ok].abs().mean():.3f})"
                    )
                sign = ((pred > 0) == (held_target > 0)).float().mean()
                line += f" | held-out L1 {(pred - held_target).abs().mean():.3f}, sign accuracy {sign:.2f}"
            print(f"{line} | {time.perf_counter() - t0:.0f} s", flush=True)


if __name__ == "__main__":
    main()
