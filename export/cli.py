"""``fourrc heads --checkpoint PATH --out DIR [--fp16 | --int8]``: write the head models and manifest.json.

``--cache DIR`` instead of ``--out`` exports into the server's cache layout
(``DIR/<checkpoint-hash>[-fp16]/``, what ``fourrc serve`` looks for in ``FOURRC_ONNX_CACHE_DIR``),
or reuses a valid export already there: the Docker image runs this at build time.

Without ``--checkpoint`` the default model is exported (``fourrc.model.load_default_model``: the
shipped checkpoint or ``$FOURRC_CHECKPOINT``, else the seeded random tiny model, with a warning).
The export is written into a temporary folder beside DIR and swapped in when complete; DIR may be
absent, empty or a previous export (anything else is refused).
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

from .manifest import MANIFEST_NAME

# torch's dynamo exporter emits opset 18 and later (17 fails in ONNX Runtime's graph check).
MIN_OPSET = 18


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--checkpoint",
        type=Path,
        default=None,
        help="checkpoint directory (fourrc, released 4RC or DA3 layout) or hf:OWNER/NAME; default: the default model",
    )
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--out", type=Path, help="output folder (created)")
    where.add_argument(
        "--cache", type=Path, help="the server's ONNX cache folder (FOURRC_ONNX_CACHE_DIR): export there unless present"
    )
    parser.add_argument(
        "--fp16", action="store_true", help="half-precision heavy layers, fp32 I/O (for CUDA/TensorRT; slower on CPU)"
    )
    parser.add_argument(
        "--int8",
        action="store_true",
        help="int8 heads for the CPU (FOURRC_HEAD_PRECISION=int8): static int8 convs (geometry and scaled geometry, "
        "calibrated on the model's own latents of a synthetic scene), dynamic int8 MatMuls (motion), fp32 camera",
    )
    parser.add_argument(
        "--opset", type=int, default=None, help=f"ONNX opset, {MIN_OPSET} or later (default: the pinned one)"
    )


def run(args: argparse.Namespace) -> int:
    import logging

    from . import exporter

    logging.basicConfig(level=logging.INFO, format="%(message)s")
    if args.int8 and args.fp16:
        raise ValueError("--int8 and --fp16 exclude each other (int8 heads are made from the fp32 export)")
    if args.opset is not None:  # before the model loads and a minute of exporting
        import onnx

        newest = onnx.defs.onnx_opset_version()
        if not MIN_OPSET <= args.opset <= newest:
            raise ValueError(f"--opset must be in [{MIN_OPSET}, {newest}] (this onnx's newest); got {args.opset}")
    if args.checkpoint is not None:
        from fourrc.model.checkpoint import load_checkpoint

        model, info = load_checkpoint(args.checkpoint)
    else:
        from fourrc.model.default import load_default_model

        model, info = load_default_model()

    opset = exporter.OPSET if args.opset is None else args.opset
    try:
        return _export(args, exporter, model, info, opset)
    except exporter.ExportError as exc:  # e.g. an opset the exporter cannot reach: one line, status 2
        raise ValueError(str(exc)) from exc


def _export(args, exporter, model, info, opset: int) -> int:
    if args.cache is not None:
        path = exporter.ensure_export(model, info, args.cache, fp16=args.fp16, opset=opset, int8=args.int8)
        print(json.dumps({"cache": str(path), "checkpoint": info.hash, "preset": info.preset}, indent=2))
        return 0
    out: Path = args.out
    if out.exists() and (not out.is_dir() or (any(out.iterdir()) and not (out / MANIFEST_NAME).exists())):
        raise ValueError(f"{out} exists and is not an export folder; refusing to overwrite it")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        if args.int8:
            from .quantize import quantize_model_export

            with tempfile.TemporaryDirectory(prefix=f".{out.name}.fp32-", dir=out.parent) as fp32:
                exporter.export_heads(model, fp32, checkpoint_hash=info.hash, preset=info.preset, opset=opset)
                manifest = quantize_model_export(model, Path(fp32), tmp)
        else:
            manifest = exporter.export_heads(
                model, tmp, checkpoint_hash=info.hash, preset=info.preset, fp16=args.fp16, opset=opset
            )
        exporter.set_published_mode(tmp)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
            out.rename(old / out.name)
            tmp.rename(out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(out)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    summary = {
        "out": str(out),
        "checkpoint": info.hash,
        "preset": info.preset,
        "heads": manifest["heads"],
        "absent": manifest["absent"],
        "parity_worst_ratio": {n: e["parity"]["worst_ratio"] for n, e in manifest["models"].items() if e},
    }
    if args.int8:
        summary["int8_error_vs_fp32"] = manifest["quantization"]["error_vs_fp32"]
    print(json.dumps(summary, indent=2))
    return 0
