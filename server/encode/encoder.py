"""The model behind the worker: pre-processed frames in, serialised per-frame latents out."""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from fourrc import arrays


@dataclass
class Encoded:
    frames: list[bytes]
    camera_tokens: bytes
    reference_view: int
    patch_grid: tuple[int, int]
    image_size: tuple[int, int]
    has_time_token: bool


def resolve_device(device: str = "auto") -> str:
    """``auto`` -> ``cuda`` when torch sees a GPU, else ``cpu``; ``cuda`` without one is an error."""
    import torch

    if device == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device == "cuda" and not torch.cuda.is_available():
        raise RuntimeError("FOURRC_DEVICE=cuda, but torch sees no CUDA device (a CPU build of torch?)")
    return device


class ModelEncoder:
    """Runs ``FourRC.encode`` once per video (under ``torch.inference_mode``, one video at a time),
    on ``device`` ("auto" | "cpu" | "cuda"), with the checkpoint's own pre-processing
    (``preprocess.spec_for``).  On CUDA the encoder blocks run under bf16 autocast (the official
    code's ``bf16-mixed``; the heads and the returned tokens stay fp32)."""

    def __init__(self, model, info, device: str = "auto", threads: int = 0):
        import torch

        from fourrc.model.preprocess import spec_for

        self.device = resolve_device(device)
        self.model = model.eval().to(self.device)
        self.info = info
        self.model_hash = info.hash
        self.preset = info.preset
        self.preprocessing = spec_for(model.config)
        self.autocast = torch.bfloat16 if self.device.startswith("cuda") else None
        self._lock = threading.Lock()  # one encode at a time per process: it uses every core
        if threads:
            torch.set_num_threads(threads)

    def frame_transform(self, resolution: int):
        from fourrc.model.preprocess import resize_frame

        resize = self.preprocessing.resize
        return lambda rgb: resize_frame(rgb, resolution, resize)

    def encode(self, frames: np.ndarray, timestamps: np.ndarray, dtype: str = "float16", progress=None) -> Encoded:
        """frames: (S, H, W, 3) uint8 RGB already at the processed size; timestamps: (S,) seconds."""
        import torch

        from fourrc.model.preprocess import normalize

        with self._lock, torch.inference_mode():
            images = torch.from_numpy(normalize(frames, self.preprocessing.normalization)).to(self.device)
            ts = torch.as_tensor(np.asarray(timestamps, dtype=np.float32), device=self.device)
            latent = self.model.encode(images, ts, autocast_dtype=self.autocast)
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
            camera_tokens=arrays.pack(cams),
            reference_view=int(latent.reference_view),
            patch_grid=tuple(first.patch_grid),
            image_size=tuple(first.image_size),
            has_time_token=first.time_token is not None,
        )
