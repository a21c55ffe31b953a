"""The model behind the worker: pre-processed frames in, serialised per-frame latents out."""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from fourrc.server.query.service import pack_array


@dataclass
class Encoded:
    frames: list[bytes]
    camera_tokens: bytes
    reference_view: int
    patch_grid: tuple[int, int]
    image_size: tuple[int, int]
    has_time_token: bool


class ModelEncoder:
    """Runs ``FourRC.encode`` once per video (under ``torch.inference_mode``, one video at a time)."""

    def __init__(self, model, info, device: str = "cpu", threads: int = 0):
        import torch

        self.model = model.eval().to(device)
        self.info = info
        self.device = device
        self.model_hash = info.hash
        self.preset = info.preset
        self._lock = threading.Lock()  # one encode at a time per process: it uses every core
        if threads:
            torch.set_num_threads(threads)

    def frame_transform(self, resolution: int):
        from fourrc.model.preprocess import resize_frame

        return lambda rgb: resize_frame(rgb, resolution)

    def encode(self, frames: np.ndarray, timestamps: np.ndarray, dtype: str = "float16", progress=None) -> Encoded:
        """frames: (S, H, W, 3) uint8 RGB already at the processed size; timestamps: (S,) seconds."""
        import torch

        from fourrc.model.preprocess import preprocess_frames

        with self._lock, torch.inference_mode():
            H, W = frames.shape[1:3]
            images = preprocess_frames(frames, resolution=max(H, W)).to(self.device)
            ts = torch.as_tensor(np.asarray(timestamps, dtype=np.float32), device=self.device)
            latent = self.model.encode(images, ts)
            if progress is not None:
                progress(1.0)
            records = latent.split()
        blobs = [r.to_bytes(dtype=dtype) for r in records]
        # The camera tokens of all frames, in the latent dtype: /cameras then decodes exactly the
        # values a per-frame geometry query reads from the frame records.
        cams = np.stack([r.camera_token for r in records]).astype(dtype)
        first = records[0]
        return Encoded(
            frames=blobs,
            camera_tokens=pack_array(cams),
            reference_view=int(latent.reference_view),
            patch_grid=tuple(first.patch_grid),
            image_size=tuple(first.image_size),
            has_time_token=first.time_token is not None,
        )
