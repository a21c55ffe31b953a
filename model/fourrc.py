"""``FourRC``: the composed 4RC network (paper §3): encoder E, geometry head D_g, optional camera
encoder (DA3 pose conditioning) and motion head D_m.

State-dict prefixes: ``encoder.*`` (DA3's ``backbone.pretrained.*`` names + ``time_embed.*``),
``geometry_head.dpt.*`` (DA3 ``head.*``), ``geometry_head.camera.*`` (DA3 ``cam_dec.*``),
``camera_encoder.*`` (DA3 ``cam_enc.*``), ``motion_head.*``.  Loading a DA3 checkpoint is
therefore a prefix rename (``checkpoint.py``).

Encode once, query any time:

- :meth:`FourRC.encode` runs the encoder over a clip and returns the latent F as a ``VideoLatent``
  (per frame: 4 out-layer patch feature maps, the camera token, the time token);
- :meth:`FourRC.decode_geometry` runs the geometry head on any subset of frames of a latent;
- :meth:`FourRC.decode_motion` runs the motion head on (source, target) frame pairs:
  ΔP from source frame i at t_i to the target frame's time τ.  For τ = t_i the displacement is zero
  by definition (P_i^{t_i→t_i} = P_i^{t_i}), so those pairs get zeros without running the head.
"""

from __future__ import annotations

from contextlib import nullcontext
from typing import Any

import torch
from torch import nn

from . import world_frame
from .config import ModelConfig
from .encoder import AnyViewEncoder, EncoderOutput
from .heads.camera_encoder import CameraEncoder
from .heads.geometry_head import GeometryHead
from .latent import VideoLatent


def _chunked(fn, n: int, chunk_size: int) -> dict[str, torch.Tensor]:
    """``fn(slice)`` over ``range(n)`` in chunks, outputs concatenated along dim 0."""
    if chunk_size < 1:
        raise ValueError("chunk_size must be >= 1")
    outs = [fn(slice(i, min(i + chunk_size, n))) for i in range(0, n, chunk_size)]
    if len(outs) == 1:
        return outs[0]
    return {k: torch.cat([o[k] for o in outs]) for k in outs[0]}


class MotionUnavailableError(RuntimeError):
    """Motion was asked of a model without a motion head / time token (e.g. a DA3 checkpoint)."""


class FourRC(nn.Module):
    """``FourRC(ModelConfig | preset name)``.  See the module docstring and ``docs/architecture.md``."""

    def __init__(self, config: ModelConfig | str) -> None:
        super().__init__()
        if isinstance(config, str):
            config = ModelConfig(preset=config)
        self.config = config
        p = config.arch
        self.preset = p
        self.encoder = AnyViewEncoder(p, time_token=config.time_token)
        self.geometry_head = GeometryHead.from_preset(p)
        self.camera_encoder = CameraEncoder(p) if config.camera_encoder else None
        # Set by load_checkpoint / the default model; stored in every latent this model encodes so
        # that latents and exported heads of different weights are never mixed.
        self.checkpoint_hash = ""
        self.motion_head = None
        if config.motion_head:
            if p.released_design:
                from .heads.motion_decoder import MotionDecoderHead as Head
            else:
                from .heads.motion import MotionHead as Head
            self.motion_head = Head.from_preset(p)

    # ------------------------------------------------------------------ helpers
    @property
    def has_motion(self) -> bool:
        return self.motion_head is not None and self.encoder.has_time_token

    @property
    def device(self) -> torch.device:
        return self.encoder.pos_embed.device

    @property
    def default_ref_view_strategy(self) -> str:
        """The released 4RC takes the first view as reference (its camera is the world); fourrc's
        first design selects one as DA3 does."""
        return "first" if self.preset.released_design else "saddle_balanced"

    def _require_motion(self) -> None:
        if not self.has_motion:
            raise MotionUnavailableError(
                f"this model ({self.config.preset}, time_token={self.config.time_token}, "
                f"motion_head={self.config.motion_head}) has no motion head: it answers geometry only "
                "(a DA3 checkpoint has no 4RC time token or motion head)"
            )

    # ------------------------------------------------------------------ encode
    @torch.inference_mode()
    def encode(
        self,
        images: torch.Tensor,
        timestamps: Any,
        extrinsics: torch.Tensor | None = None,
        intrinsics: torch.Tensor | None = None,
        *,
        ref_view_strategy: str | None = None,
        autocast_dtype: torch.dtype | None = None,
        frame_indices: Any = None,
    ) -> VideoLatent | list[VideoLatent]:
        """Encode a clip.

        ``images`` (S, 3, H, W) or (B, S, 3, H, W), normalised as ``preprocess.spec_for(config)``
        says (the released design: [0, 1]; fourrc's: ImageNet mean/std), H and W multiples of 14
        (``preprocess.preprocess_frames``).  ``ref_view_strategy`` None: the design's default.  ``timestamps`` (S,) or (B, S) seconds.
        ``extrinsics`` (S|B,S, 3|4, 4) world-to-camera and ``intrinsics`` (S|B,S, 3, 3) pixels:
        optional pose conditioning through the camera encoder (both or neither).
        ``autocast_dtype`` (e.g. ``torch.bfloat16``) runs the encoder blocks under autocast on the
        model's device; the camera encoder and the returned tokens are fp32.
        ``frame_indices`` (S,) frame numbers stored in the latent (default 0..S-1).

        Returns a ``VideoLatent`` for (S, ...) input, a list of B for (B, S, ...) input.
        """
        batched = images.ndim == 5
        if images.ndim not in (4, 5) or images.shape[-3] != 3:
            raise ValueError(f"images must be (S, 3, H, W) or (B, S, 3, H, W), got {tuple(images.shape)}")
        x = images if batched else images[None]
        B, S, _, H, W = x.shape
        device = self.device
        x = x.to(device=device, dtype=self.encoder.pos_embed.dtype)
        ts = torch.as_tensor(timestamps, dtype=torch.float64).cpu()
        if ts.numel() == S and B > 1:
            ts = ts.reshape(1, S).expand(B, S)  # one set of timestamps for every clip of the batch
        ts = ts.reshape(B, S)
        if (extrinsics is None) != (intrinsics is None):
            raise ValueError("pass both extrinsics and intrinsics, or neither")
        cam_tokens = None
        if extrinsics is not None:
            if self.camera_encoder is None:
                raise ValueError("this model has no camera encoder: pose conditioning is unavailable")
            ext = extrinsics.to(device).reshape(B, S, *extrinsics.shape[-2:])
            ixt = intrinsics.to(device).reshape(B, S, 3, 3)
            cam_tokens = self.camera_encoder(ext, ixt, (H, W))
        amp = (
            torch.autocast(device_type=device.type, dtype=autocast_dtype)
            if autocast_dtype is not None
            else nullcontext()
        )
        with amp:
            out: EncoderOutput = self.encoder(
                x, ts.to(device), cam_tokens, ref_view_strategy=ref_view_strategy or self.default_ref_view_strategy
            )
        idx = torch.arange(S) if frame_indices is None else torch.as_tensor(frame_indices, dtype=torch.long).reshape(S)
        latents = [self._latent(out, b, ts[b], idx, (H, W)) for b in range(B)]
        return latents if batched else latents[0]

    def _latent(
        self, out: EncoderOutput, b: int, timestamps: torch.Tensor, indices: torch.Tensor, image_size
    ) -> VideoLatent:
        return VideoLatent(
            patch_tokens=out.patch_tokens[b].float(),
            camera_tokens=out.camera_token[b].float(),
            time_tokens=None if out.time_token is None else out.time_token[b].float(),
            timestamps=timestamps.clone(),
            indices=indices.clone(),
            reference_view=int(out.reference_view[b]),
            preset=self.config.preset,
            image_size=tuple(int(v) for v in image_size),
            model_hash=self.checkpoint_hash,
        )

    # ------------------------------------------------------------------ decode
    @torch.inference_mode()
    def decode_geometry(
        self, latent: VideoLatent, use_ray_pose: bool = False, chunk_size: int = 8
    ) -> dict[str, torch.Tensor]:
        """Geometry of every frame in ``latent`` (batch B = its frames): ``depth`` (B, H, W),
        ``depth_conf``, ``rays`` (B, 8h, 8w, 6), ``ray_conf``, ``extrinsics`` (B, 3, 4)
        world-to-camera, ``intrinsics`` (B, 3, 3), ``points`` (B, H, W, 3) world.

        Frames are decoded independently, ``chunk_size`` at a time (as DA3's head does): the
        full-resolution DPT maps of a long clip would not fit in memory at once."""
        dev = self.device
        pt, ct = latent.patch_tokens, latent.camera_tokens
        return _chunked(
            lambda sl: self.geometry_head(pt[sl].to(dev), ct[sl].to(dev), use_ray_pose=use_ray_pose),
            len(latent),
            chunk_size,
        )

    @torch.inference_mode()
    def decode_motion(
        self,
        source: VideoLatent,
        target: VideoLatent,
        source_depth_conf: torch.Tensor | None = None,
        chunk_size: int = 8,
    ) -> dict[str, torch.Tensor]:
        """ΔP for B (source frame, target frame) pairs, ``source[k]`` -> time of ``target[k]``:
        ``motion`` (B, H, W, 3) world displacement, ``motion_conf`` (B, H, W).

        Pairs whose target timestamp equals the source's (τ = t_i) get zero motion without running
        the motion head; their ``motion_conf`` is the source frame's ``depth_conf`` (P_i(t_i) is the
        base point map, whose only uncertainty is the depth's; the server answers the same).  Pass
        ``source_depth_conf`` (B, H, W) when it is already computed, else the geometry head runs on
        those source frames."""
        self._require_motion()
        if source.time_tokens is None or target.time_tokens is None:
            raise MotionUnavailableError("motion needs latents with time tokens (encoded by a 4RC model)")
        if len(source) != len(target):
            raise ValueError(f"decode_motion pairs frames: {len(source)} sources vs {len(target)} targets")
        if tuple(source.patch_tokens.shape[1:]) != tuple(target.patch_tokens.shape[1:]):
            raise ValueError("source and target latents must have the same patch grid and width")
        dev = self.device
        n = len(source)
        h, w = source.patch_tokens.shape[2:4]
        H, W = h * self.preset.patch_size, w * self.preset.patch_size
        motion = torch.zeros(n, H, W, 3, device=dev)
        conf = torch.empty(n, H, W, device=dev)
        same = source.timestamps.detach().cpu().double() == target.timestamps.detach().cpu().double()
        run = torch.nonzero(~same).flatten()
        still = torch.nonzero(same).flatten()
        if run.numel():
            sp, tp, tt = source.patch_tokens[run], target.patch_tokens[run], target.time_tokens[run]
            out = _chunked(
                lambda sl: self.motion_head(sp[sl].to(dev), tp[sl].to(dev), tt[sl].to(dev)), run.numel(), chunk_size
            )
            motion[run.to(dev)] = out["motion"].float()
            conf[run.to(dev)] = out["motion_conf"].float()
        if still.numel():
            if source_depth_conf is None:
                tok = source.patch_tokens[still]
                source_conf = _chunked(lambda sl: self.geometry_head.dense(tok[sl].to(dev)), still.numel(), chunk_size)[
                    "depth_conf"
                ]
            else:
                source_conf = source_depth_conf[still].to(dev)
            conf[still.to(dev)] = source_conf.float()
        return {"motion": motion, "motion_conf": conf}

    # ------------------------------------------------------------------ end to end
    @torch.inference_mode()
    def forward(
        self,
        images: torch.Tensor,
        timestamps: Any,
        motion_source: int | None = None,
        extrinsics: torch.Tensor | None = None,
        intrinsics: torch.Tensor | None = None,
        use_ray_pose: bool = False,
        ref_view_strategy: str | None = None,
    ) -> dict[str, torch.Tensor]:
        """End to end on one clip ``images`` (S, 3, H, W): the geometry outputs of every frame,
        ``reference_view`` (0-d long) and, with ``motion_source=i``, ``motion`` /
        ``motion_conf`` (S, H, W, ...) = ΔP from frame i to every frame's time.

        Unlike ``decode_*`` (the encoder's reference-view frame, as DA3), everything is in frame
        0's camera, the paper's world frame (``world_frame``; what the server answers), unless
        camera poses were given (then the world is theirs)."""
        if images.ndim != 4:
            raise ValueError("forward takes one clip (S, 3, H, W); use encode() for batches")
        if motion_source is not None:
            self._require_motion()
        latent = self.encode(images, timestamps, extrinsics, intrinsics, ref_view_strategy=ref_view_strategy)
        out = self.decode_geometry(latent, use_ray_pose=use_ray_pose)
        out["reference_view"] = torch.tensor(latent.reference_view)
        if motion_source is not None:
            S = len(latent)
            if not -S <= motion_source < S:
                raise IndexError(f"motion_source {motion_source} out of range for {S} frames")
            i = motion_source % S
            src = latent.select([i] * S)
            out.update(self.decode_motion(src, latent, out["depth_conf"][i : i + 1].expand(S, -1, -1)))
        if extrinsics is None:
            out = world_frame.rebase_outputs(out, out["extrinsics"][0].clone())
        return out
