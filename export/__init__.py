"""fourrc.export: ONNX export of the heads, the manifest, and the ONNX Runtime session loader.

Names are exported lazily, so that the API process can ``load_heads`` (numpy + onnxruntime) without
importing torch, which only the exporter needs::

    from fourrc.export import load_heads, HeadSessions, HeadSession, StaleExportError   # no torch
    from fourrc.export import export_heads, ensure_export                        # torch
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS: dict[str, str] = {
    # manifest (stdlib only)
    "FORMAT_VERSION": "manifest",
    "MANIFEST_NAME": "manifest",
    "MIN_GRID": "manifest",
    "MIN_FRAME_SIDE": "manifest",
    "SCALED_DIVISORS": "manifest",
    "ExportError": "manifest",
    "IncompleteExportError": "manifest",
    "StaleExportError": "manifest",
    "ExportParityError": "manifest",
    "read_manifest": "manifest",
    "check_export": "manifest",
    # runtime (numpy + onnxruntime)
    "load_heads": "runtime",
    "HeadSessions": "runtime",
    "HeadSession": "runtime",
    "TensorSpec": "runtime",
    "output_grid": "runtime",
    "session_options": "runtime",
    "default_providers": "runtime",
    # exporter (torch)
    "export_heads": "exporter",
    "ensure_export": "exporter",
    "cache_key": "exporter",
    "TOLERANCE_FP32": "exporter",
    "TOLERANCE_FP16": "exporter",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    mod = _EXPORTS.get(name)
    if mod is None:
        raise AttributeError(f"module 'fourrc.export' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{mod}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
