"""``fourrc presets``: the model presets with their parameter counts per part.

Counts are ``state_dict`` element counts of the parts we build, on ``torch.device("meta")`` (no
memory, instant even for the giant).  Like the DA3 spec's table, DualDPT's one shared aux
LayerNorm is counted under each of its 4 names.  The DA3 columns (encoder without the time token,
geometry head = DualDPT + camera decoder, camera encoder) equal DA3's measured numbers; DA3's
giant also has a 3DGS head (35.63 M) that 4RC does not build.
"""

from __future__ import annotations

import argparse
import json


def _numel(module) -> int:
    return 0 if module is None else sum(t.numel() for t in module.state_dict().values())


def part_counts(preset: str) -> dict[str, int]:
    """Parameter counts of a full 4RC model of ``preset`` (time token, camera encoder, motion
    head): ``encoder`` (incl. ``time_token``), ``geometry_head`` (= ``dualdpt`` +
    ``camera_decoder``), ``camera_encoder``, ``motion_head``, ``total``."""
    import torch

    from .config import ModelConfig
    from .fourrc import FourRC

    with torch.device("meta"):
        m = FourRC(ModelConfig(preset=preset))
    c = {
        "encoder": _numel(m.encoder),
        "time_token": _numel(m.encoder.time_embed)
        + (m.encoder.time_token.numel() if m.encoder.time_token is not None else 0),
        "dualdpt": _numel(m.geometry_head.dpt),
        "camera_decoder": _numel(m.geometry_head.camera),
        "geometry_head": _numel(m.geometry_head),
        "camera_encoder": _numel(m.camera_encoder),
        "motion_head": _numel(m.motion_head),
    }
    c["total"] = _numel(m)
    return c


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def run(args: argparse.Namespace) -> int:
    from .presets import PRESETS

    rows = {name: part_counts(name) for name in PRESETS}
    if args.json:
        print(
            json.dumps({name: {"preset": PRESETS[name].to_dict(), "params": rows[name]} for name in PRESETS}, indent=2)
        )
        return 0
    M = 1e6
    head = (
        f"{'preset':9s} {'dim':>5s} {'depth':>5s} {'heads':>5s} {'out_layers':>14s} "
        f"{'encoder':>9s} {'(time)':>7s} {'geometry':>9s} {'(dpt':>7s} {'cam_dec)':>8s} "
        f"{'cam_enc':>8s} {'motion':>8s} {'total':>9s}   DA3"
    )
    print(head)
    for name, p in PRESETS.items():
        c = rows[name]
        print(
            f"{name:9s} {p.embed_dim:5d} {p.depth:5d} {p.num_heads:5d} {','.join(map(str, p.out_layers)):>14s} "
            f"{c['encoder'] / M:9.2f} {c['time_token'] / M:7.2f} {c['geometry_head'] / M:9.2f} "
            f"{c['dualdpt'] / M:7.2f} {c['camera_decoder'] / M:8.2f} {c['camera_encoder'] / M:8.2f} "
            f"{c['motion_head'] / M:8.2f} {c['total'] / M:9.2f}   {p.da3_name or '-'}"
        )
    print("millions of parameters (state_dict elements; DualDPT's shared aux LayerNorm counted 4x, as DA3's table)")
    return 0
