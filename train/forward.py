"""The differentiable training pass of a ``FourRC`` (no ``inference_mode``).

``FourRC.encode`` / ``decode_*`` are decorated with ``torch.inference_mode`` for serving, so
training composes the same submodules the same way (``model/fourrc.py``):

- ``model.encoder(images (1, S, 3, H, W), timestamps (1, S), None, ref_view_strategy)`` ->
  patch tokens (S, 4, h, w, 2C), camera tokens, time tokens, reference view (as ``encode``);
- ``model.geometry_head.dpt(patch_tokens)`` -> depth, depth_conf, ray, ray_conf and
  ``model.geometry_head.camera(camera_tokens)`` -> the 9-d pose encoding (``GeometryHead.forward``
  minus the non-differentiable-by-design decoding to matrices, which the losses do not need);
- ``model.motion_head(source_tokens, target_tokens, target_time_tokens)`` on the pairs
  (query q, target k) for every k != q (``decode_motion``; for τ = t_q the motion is zero by
  definition and the head does not run).

Nothing in ``fourrc.model`` is changed; the outputs are those the served model computes (checked
by ``tests/train/test_forward.py`` against ``FourRC.encode`` + ``decode_geometry`` /
``decode_motion``).
"""

from __future__ import annotations

import torch


def forward_train(model, images: torch.Tensor, timestamps: torch.Tensor, query: int, ref_view_strategy: str = "saddle_balanced") -> dict:
    """One clip ``images`` (S, 3, H, W), ``timestamps`` (S,) s, query frame ``query``.

    Returns ``depth``/``depth_conf`` (S, H, W), ``rays`` (S, 8h, 8w, 6), ``ray_conf``,
    ``pose_enc`` (S, 9), ``motion``/``motion_conf`` (S-1, H, W, ...) for the frames ``targets``
    (all but the query, in order), ``reference_view`` (int)."""
    S = images.shape[0]
    enc = model.encoder(images[None], timestamps.reshape(1, S).to(images.device), None, ref_view_strategy=ref_view_strategy)
    pt = enc.patch_tokens[0]
    geo = model.geometry_head.dpt(pt)
    pose_enc = model.geometry_head.camera(enc.camera_token[0])
    targets = [k for k in range(S) if k != query]
    out = {
        "depth": geo["depth"],
        "depth_conf": geo["depth_conf"],
        "rays": geo["ray"],
        "ray_conf": geo["ray_conf"],
        "pose_enc": pose_enc,
        "targets": targets,
        "reference_view": int(enc.reference_view[0]),
    }
    if targets:
        src = pt[query : query + 1].expand(len(targets), *pt.shape[1:])
        mot = model.motion_head(src, pt[targets], enc.time_token[0][targets])
        out["motion"], out["motion_conf"] = mot["motion"], mot["motion_conf"]
    return out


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
