"""Presets, ModelConfig, parameter counts vs DA3's measured table, lazy exports, `fourrc presets`."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

import pytest

from fourrc.model.config import ModelConfig
from fourrc.model.presets import PRESETS, get_preset

# DA3's parameter counts per preset (millions, state_dict elements, shared aux LayerNorm counted 4x)
DA3_TABLE = {
    "small": dict(total=34.30, backbone=22.06, head=3.87, cam_dec=1.19, cam_enc=7.18, gs_head=0.0),
    "base": dict(total=135.37, backbone=86.58, head=15.39, cam_dec=4.74, cam_enc=28.66, gs_head=0.0),
    "large": dict(total=410.94, backbone=304.37, head=47.23, cam_dec=8.41, cam_enc=50.93, gs_head=0.0),
    "giant": dict(total=1355.67, backbone=1136.49, head=50.12, cam_dec=18.91, cam_enc=114.53, gs_head=35.63),
}


def test_da3_presets_have_da3s_architecture_numbers():
    s, b, lg, g = (PRESETS[n] for n in ("small", "base", "large", "giant"))
    assert (s.embed_dim, s.depth, s.num_heads, s.out_layers, s.alt_start) == (384, 12, 6, (5, 7, 9, 11), 4)
    assert (b.embed_dim, b.depth, b.num_heads, b.dpt_features, b.dpt_out_channels) == (
        768,
        12,
        12,
        128,
        (96, 192, 384, 768),
    )
    assert (lg.embed_dim, lg.depth, lg.out_layers, lg.alt_start, lg.global_blocks) == (
        1024,
        24,
        (11, 15, 19, 23),
        8,
        tuple(range(9, 24, 2)),
    )
    assert (g.embed_dim, g.depth, g.num_heads, g.ffn, g.out_layers, g.alt_start) == (
        1536,
        40,
        24,
        "swiglu",
        (19, 27, 33, 39),
        13,
    )
    assert g.global_blocks[0] == 13 and len(g.global_blocks) == 14  # giant's first global block is alt_start itself
    assert all(p.ffn == "mlp" for p in (s, b, lg))
    assert get_preset("da3-large") is lg


def test_giant_is_the_papers_model_and_motion_scales_with_the_preset():
    g = PRESETS["giant"]
    assert (g.motion_layers, g.motion_dim, g.motion_heads) == (4, 1536, 16)
    for name in ("tiny", "small", "base", "large"):
        p = PRESETS[name]
        assert (p.motion_layers, p.motion_dim, p.motion_heads) == (4, p.embed_dim, p.embed_dim // 64)
    t = PRESETS["tiny"]
    assert (t.embed_dim, t.depth, t.num_heads, t.head_dim, t.out_layers, t.alt_start) == (
        192,
        10,
        3,
        64,
        (3, 5, 7, 9),
        2,
    )
    assert t.global_blocks == (3, 5, 7, 9) and (t.dpt_features, t.dpt_out_channels) == (32, (24, 48, 96, 192))


def test_model_config_json_round_trip_and_validation():
    c = ModelConfig(preset="tiny", motion_head=False, default_resolution=252)
    assert ModelConfig.from_json(c.to_json()) == c
    assert json.loads(c.to_json())["default_resolution"] == 252
    with pytest.raises(KeyError):
        ModelConfig(preset="huge")
    with pytest.raises(ValueError):
        ModelConfig.from_dict({"preset": "tiny", "colour": "red"})
    with pytest.raises(ValueError, match="time_token"):
        ModelConfig(preset="tiny", time_token=False, motion_head=True)


@pytest.mark.parametrize("name", ["small", "base", "large", "giant"])
def test_da3_parts_match_the_measured_parameter_table(name):
    from fourrc.model.cli_presets import part_counts

    c = part_counts(name)
    ref = DA3_TABLE[name]
    M = 1e6
    backbone = (c["encoder"] - c["time_token"]) / M
    assert backbone == pytest.approx(ref["backbone"], abs=0.006)
    assert c["dualdpt"] / M == pytest.approx(ref["head"], abs=0.006)
    assert c["camera_decoder"] / M == pytest.approx(ref["cam_dec"], abs=0.006)
    assert c["camera_encoder"] / M == pytest.approx(ref["cam_enc"], abs=0.006)
    # everything DA3 has except its 3DGS head, which 4RC does not build
    da3_built = backbone + (c["dualdpt"] + c["camera_decoder"] + c["camera_encoder"]) / M
    assert da3_built == pytest.approx(ref["total"] - ref["gs_head"], abs=0.02)
    assert c["geometry_head"] == c["dualdpt"] + c["camera_decoder"]
    assert c["total"] == c["encoder"] + c["geometry_head"] + c["camera_encoder"] + c["motion_head"]
    assert c["time_token"] > 0 and c["motion_head"] > 0


def test_fourrc_presets_command_lists_every_preset(capsys):
    from fourrc.model import cli_presets

    parser = argparse.ArgumentParser()
    cli_presets.add_arguments(parser)
    assert cli_presets.run(parser.parse_args([])) == 0
    out = capsys.readouterr().out
    rows = {line.split()[0]: line for line in out.splitlines()[1:] if line.split() and line.split()[0] in PRESETS}
    assert set(rows) == set(PRESETS)
    assert "da3-giant" in rows["giant"] and rows["small"].split()[5] == "22.26"  # encoder incl. time token
    assert cli_presets.run(parser.parse_args(["--json"])) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["tiny"]["preset"]["embed_dim"] == 192 and data["giant"]["params"]["total"] > 1.3e9


def test_importing_the_package_presets_and_config_does_not_import_torch():
    code = (
        "import sys, fourrc.model, fourrc.model.presets, fourrc.model.config;"
        "from fourrc.model import ModelConfig, PRESETS;"
        "print('torch' in sys.modules); sys.exit(1 if 'torch' in sys.modules else 0)"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_lazy_exports_resolve():
    import fourrc.model as m

    assert m.FourRC.__name__ == "FourRC" and m.load_checkpoint.__module__ == "fourrc.model.checkpoint"
    with pytest.raises(AttributeError):
        m.DoesNotExist  # noqa: B018
