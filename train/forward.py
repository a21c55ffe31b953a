"""The differentiable training pass of a ``FourRC`` (no ``inference_mode``).

``FourRC.encode`` / ``decode_*`` are decorated with ``torch.inference_mode`` for serving, so
training composes the same submodules the same way (``model/fourrc.py``):

- ``model.encoder(images (1, S, 3, H, W), timestamps (1, S), None, ref_view_strategy)`` ->
  patch tokens (S, 4, h, w, 2C), camera tokens, time tokens, reference view (as ``encode``);
- ``model.geometry_head.dense(patch_tokens)`` -> depth, depth_conf, ray, ray_conf and
  ``model.geometry_head.pose_encoding(camera_tokens)`` -> the 9-d pose encoding, both in fp32
  under any autocast, as served (``GeometryHead.forward`` minus the non-differentiable-by-design
  decoding to matrices, which the losses do not need);
- ``model.motion_head(source_tokens, target_tokens, target_time_tokens)`` on the pairs
  (query q, target k) for every k != q (``decode_motion``; for τ = t_q the motion is zero by
  definition and the head does not run).

Nothing in ``fourrc.model`` is changed; the outputs are those the served model computes (checked
by ``tests/train/test_forward.py`` against ``FourRC.encode`` + ``decode_geometry`` /
``decode_motion``).
"""

from __future__ import annotations

import contextlib
import math

import torch


def forward_train(
    model,
    images: torch.Tensor,
    timestamps: torch.Tensor,
    query: int,
    ref_view_strategy: str = "saddle_balanced",
    dense: bool = True,
    motion: bool = True,
) -> dict:
    """One clip ``images`` (S, 3, H, W), ``timestamps`` (S,) s, query frame ``query``.

    Returns ``depth``/``depth_conf`` (S, H, W), ``rays`` (S, 8h, 8w, 6), ``ray_conf``,
    ``pose_enc`` (S, 9), ``motion``/``motion_conf`` (S-1, H, W, ...) for the frames ``targets``
    (all but the query, in order), ``reference_view`` (int), ``ray_hw``.  ``dense=False`` skips the DPT
    (no depth / rays), ``motion=False`` the motion head: a phase whose losses do not use them
    (weight 0) then costs only the encoder and the camera decoder (~1/5 of a full step on CPU)."""
    return forward_train_batch(model, images[None], timestamps[None], [query], ref_view_strategy, dense, motion)[0]


def forward_clips(model, clips, ref_view_strategy: str = "saddle_balanced", dense: bool = True, motion: bool = True):
    """:func:`forward_train_batch` over ``clips`` of one shape (``.images``, ``.timestamps``,
    ``.query`` each, as ``train.data`` samples them), stacked onto the model's device."""
    dev = next(model.parameters()).device
    images = torch.stack([c.images for c in clips]).to(dev)
    times = torch.stack([c.timestamps for c in clips]).to(dev)
    return forward_train_batch(model, images, times, [c.query for c in clips], ref_view_strategy, dense, motion)


def forward_train_batch(
    model,
    images: torch.Tensor,
    timestamps: torch.Tensor,
    queries: list[int],
    ref_view_strategy: str = "saddle_balanced",
    dense: bool = True,
    motion: bool = True,
) -> list[dict]:
    """B clips of one shape, ``images`` (B, S, 3, H, W), ``timestamps`` (B, S), one query frame per
    clip: one encoder pass, one DPT pass over the B·S frames, one motion-head pass over the
    B·(S-1) (query, target) pairs.  Returns :func:`forward_train`'s dict per clip."""
    B, S = images.shape[:2]
    frozen = not any(p.requires_grad for p in model.encoder.parameters())  # no graph to keep
    with torch.set_grad_enabled(torch.is_grad_enabled() and not frozen):
        enc = model.encoder(images, timestamps.to(images.device), None, ref_view_strategy=ref_view_strategy)
    pt = enc.patch_tokens  # (B, S, 4, h, w, 2C)
    pose_enc = model.geometry_head.pose_encoding(enc.camera_token.reshape(B * S, -1)).reshape(B, S, -1)
    outs = [
        {
            "pose_enc": pose_enc[b],
            "camera_tokens": enc.camera_token[b],
            "patch_tokens": pt[b, :, -1],  # the last level (S, h, w, 2C), for the correspondence loss
            "targets": [k for k in range(S) if k != queries[b]],
            "reference_view": int(enc.reference_view[b]),
            "ray_hw": (8 * pt.shape[3], 8 * pt.shape[4]),  # the DPT's ray-map size (8h, 8w)
        }
        for b in range(B)
    ]
    if dense:
        geo = model.geometry_head.dense(pt.reshape(B * S, *pt.shape[2:]))
        for b, out in enumerate(outs):
            out.update(
                depth=geo["depth"][b * S : (b + 1) * S],
                depth_conf=geo["depth_conf"][b * S : (b + 1) * S],
                rays=geo["ray"][b * S : (b + 1) * S],
                ray_conf=geo["ray_conf"][b * S : (b + 1) * S],
            )
    if motion and S > 1:
        K = S - 1
        src = torch.cat([pt[b, q : q + 1].expand(K, *pt.shape[2:]) for b, q in enumerate(queries)])
        tgt = torch.cat([pt[b, out["targets"]] for b, out in enumerate(outs)])
        times = torch.cat([enc.time_token[b, out["targets"]] for b, out in enumerate(outs)])
        mot = model.motion_head(src, tgt, times)
        for b, out in enumerate(outs):
            out["motion"], out["motion_conf"] = (
                mot["motion"][b * K : (b + 1) * K],
                mot["motion_conf"][b * K : (b + 1) * K],
            )
    return outs


@torch.no_grad()
def init_for_training(model) -> None:
    """Training-time initialisation of the camera decoder's output layers (our choice; the paper
    starts from DA3's weights, which we cannot use): the quaternion bias to the identity (0, 0, 0, 1)
    and the FoV bias to 1 rad (mid-range of the synth's 45-75°), so that the ReLU on the FoV output
    starts active and the initial cameras are sane.  The weights of both are scaled down 10x."""
    cam = model.geometry_head.camera
    cam.fc_qvec.weight.mul_(0.1)
    cam.fc_qvec.bias.copy_(torch.tensor([0.0, 0.0, 0.0, 1.0]))
    fov = cam.fc_fov[0]
    fov.weight.mul_(0.1)
    fov.bias.fill_(1.0)
    cam.fc_t.weight.mul_(0.1)
    cam.fc_t.bias.zero_()


def sincos_position_table(grid: int, dim: int, max_cycles: float = 12.0) -> torch.Tensor:
    """(grid * grid, dim) 2-D sinusoidal table: dim/2 channels per axis (y then x), each
    sin/cos pairs of dim/4 frequencies spaced linearly from 0.5 to ``max_cycles`` half-periods
    over the grid.  Only low frequencies: the encoder resamples its 37 x 37 table to patch grids
    of ~4-9 (bicubic, no antialiasing), where faster oscillations would alias."""
    if dim % 4:
        raise ValueError("dim must be divisible by 4")
    n = dim // 4
    half_periods = torch.linspace(0.5, max_cycles, n, dtype=torch.float64)
    omega = math.pi * half_periods / grid
    pos = torch.arange(grid, dtype=torch.float64)
    ang = pos[:, None] * omega[None]  # (grid, n)
    axis = torch.cat([ang.sin(), ang.cos()], dim=1)  # (grid, 2n)
    y = axis[:, None, :].expand(grid, grid, 2 * n)
    x = axis[None, :, :].expand(grid, grid, 2 * n)
    return torch.cat([y, x], dim=-1).reshape(grid * grid, dim).float()


@torch.no_grad()
def add_position_signal(model, scale: float) -> None:
    """Add ``scale`` x :func:`sincos_position_table` to the encoder's learned position table (not
    the cls slot).  Our training-time choice: from scratch, the learned table starts at std 0.02
    (per-token norm ~0.3 next to ~8 for the patch embeddings), and the global-attention blocks see
    no RoPE (every patch at (1, 1), DA3), so tokens carry almost no absolute position across views,
    which cross-view matching (camera pose, motion) needs.  ``scale`` 0.5 gives a per-token norm
    of ~0.5 sqrt(C/2)."""
    enc = model.encoder
    table = sincos_position_table(enc.grid, enc.embed_dim).to(enc.pos_embed.dtype)
    enc.pos_embed[0, 1:] += scale * table


def camera_trunk_live(model, camera_tokens: torch.Tensor) -> float:
    """Fraction of the camera decoder's trunk output units (its second ReLU layer) whose value
    varies over ``camera_tokens`` (N >= 2, 2C): the training log's ``cam_live``.  0 means a dead
    decoder, whose pose no longer depends on the video."""
    with torch.no_grad():
        h = model.geometry_head.camera.backbone(camera_tokens.float())
    return float((h.std(0) > 1e-6).float().mean())


@contextlib.contextmanager
def motion_dpt_live(model):
    """Within the block, ``live["motion"]`` is the fraction of the motion DPT's last hidden
    channels (``output_conv2``'s ReLU, the only path from every earlier layer to ΔP) that are
    positive at some pixel of the latest motion-head pass: the training log's ``motion_live``.
    0 means a dead head: ΔP is a constant, and no gradient reaches anything before the last conv."""
    live: dict[str, float] = {}

    def hook(_module, _inputs, out):
        live["motion"] = float((out.detach() > 0).transpose(0, 1).flatten(1).any(1).float().mean())

    handle = model.motion_head.dpt.scratch.output_conv2[0].register_forward_hook(hook)
    try:
        yield live
    finally:
        handle.remove()


@torch.no_grad()
def init_camera_decoder_from_data(model, camera_tokens: torch.Tensor, generator: torch.Generator | None = None) -> None:
    """Data-dependent re-initialisation of the camera decoder (our choice; the architecture stays
    DA3's ``CameraDec``).

    Why: the decoder reads the *un-normalised* camera token (entries ~3, |x|_1 ~ 10^3 for tiny), so
    one Adam step moves a first-layer pre-activation by up to lr * |x|_1 (~0.5 at lr 5e-4): its ReLU
    units die together and the pose stops depending on the video (measured on the stage-3 model:
    0.7 % of trunk units active, cameras constant; 0 % after 500 more steps at lr 5e-4).  This
    restarts both trunk layers LSUV-style on real tokens ``camera_tokens`` (N, 2C): Gaussian
    weights over the standardised input and biases that centre every pre-activation, so each unit
    is active on about half the tokens and responds to how they differ; the output layers start
    small around the training init (identity rotation, zero translation, FoV 1 rad).  Pair it with
    ``optim.camera_lr_scale`` so the decoder does not die again."""
    cam = model.geometry_head.camera
    x = camera_tokens.float()
    for lin in (cam.backbone[0], cam.backbone[2]):
        mu, sd = x.mean(0), x.std(0).clamp_min(1e-3)
        w = torch.randn(lin.weight.shape, generator=generator) / math.sqrt(lin.in_features)
        lin.weight.copy_(w / sd)
        lin.bias.copy_(-(lin.weight @ mu))
        x = torch.relu(x @ lin.weight.T + lin.bias)
    for fc, bias in ((cam.fc_t, [0.0, 0.0, 0.0]), (cam.fc_qvec, [0.0, 0.0, 0.0, 1.0]), (cam.fc_fov[0], [1.0, 1.0])):
        fc.weight.copy_(0.01 * torch.randn(fc.weight.shape, generator=generator) / math.sqrt(fc.in_features))
        fc.bias.copy_(torch.tensor(bias))
