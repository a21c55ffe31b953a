"""Timing driver for the official 4RC forward; ``bench/vs_official.py`` runs it in the reference venv.

    PY bench/official_forward.py --reference DIR --checkpoint CKPT --images IMAGES.npz \
        [--preset small] [--seed 0] [--query 0] [--threads 2]

It never imports fourrc and holds no official code: at run time it imports the harness
``DIR/reference_4rc.py`` (which puts ``DIR/upstream`` on the path), builds ``Arc`` with
``build(preset, seed)`` and loads the checkpoint's ``model.safetensors`` into it (so the weights
are byte for byte those fourrc serves), then times ``Arc.forward`` as the official code calls it
(eval, fp32, ``torch.no_grad``, the default output conversion) on the images (S, 3, H, W) in
[0, 1] with source / query frame ``--query``.

Protocol (one JSON object per stdout line; anything else the process prints goes to stderr): after one warm-up forward it prints
``{"ready": ..., "warmup_s": ...}``; then each ``run`` line on stdin times one forward and answers
``{"seconds": s, "parts": {module: s}}`` (the parts: wall time inside ``backbone``, ``head``,
``cam_dec``, ``motion_decoder`` (all its calls) and ``track_head``, from forward hooks);
``quit`` or end of input stops it.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

PARTS = ("backbone", "head", "cam_dec", "motion_decoder", "track_head")

# The protocol gets the real stdout; whatever the official code prints goes to stderr instead.
PROTOCOL = os.fdopen(os.dup(1), "w")
os.dup2(2, 1)
sys.stdout = sys.stderr


def say(obj: dict) -> None:
    PROTOCOL.write(json.dumps(obj) + "\n")
    PROTOCOL.flush()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--reference", required=True, help="folder with reference_4rc.py and upstream/")
    ap.add_argument("--checkpoint", required=True, help="folder with model.safetensors (hub layout)")
    ap.add_argument("--images", required=True, help="npz with 'images' (S, 3, H, W) float in [0, 1]")
    ap.add_argument("--preset", default="small")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--query", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()

    import numpy as np
    import torch
    from safetensors.torch import load_model

    torch.set_num_threads(a.threads)
    sys.path.insert(0, os.path.abspath(a.reference))
    import reference_4rc  # the harness of the passed checkout (not fourrc's)

    model = reference_4rc.build(a.preset, a.seed)
    load_model(model, os.path.join(a.checkpoint, "model.safetensors"))  # shared tensors: stored once
    model.eval()
    images = torch.from_numpy(np.load(a.images)["images"]).float()
    views = [{"img": images[i : i + 1] * 2.0 - 1.0, "track_query_idx": a.query} for i in range(images.shape[0])]

    spent = dict.fromkeys(PARTS, 0.0)
    started: dict[str, list[float]] = {p: [] for p in PARTS}

    def hooks(name):
        def pre(_module, _inputs):
            started[name].append(time.perf_counter())

        def post(_module, _inputs, _outputs):
            spent[name] += time.perf_counter() - started[name].pop()

        return pre, post

    for name in PARTS:
        pre, post = hooks(name)
        getattr(model, name).register_forward_pre_hook(pre)
        getattr(model, name).register_forward_hook(post)

    def forward() -> dict:
        for p in PARTS:
            spent[p] = 0.0
        with torch.no_grad():
            t0 = time.perf_counter()
            out = model(views)  # Arc.forward, eval: its own output conversion included
            seconds = time.perf_counter() - t0
        assert len(out) == images.shape[0], "one output per view expected"
        return {"seconds": seconds, "parts": dict(spent)}

    warm = forward()
    say(
        {
            "ready": True,
            "warmup_s": warm["seconds"],
            "threads": torch.get_num_threads(),
            "torch": torch.__version__,
            "images": list(images.shape),
        }
    )
    for line in sys.stdin:
        cmd = line.strip()
        if cmd == "run":
            say(forward())
        elif cmd == "quit":
            break
        elif cmd:
            say({"error": f"unknown command {cmd!r}"})
    return 0


if __name__ == "__main__":
    sys.exit(main())
