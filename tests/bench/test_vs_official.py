"""bench/vs_official.py end to end, small: the official ``Arc`` forward and one ``POST /query`` of a
real server on the same seeded weights and frames; the bench's own checks (the server sees the
official input pixels, fourrc's answers equal the official outputs) must hold, and its report
must carry both timings.  Needs the official code (see tests/reference.py); the first run exports
the small model's heads (about a minute here)."""

from __future__ import annotations

import importlib.util
import json

from reference import oracle
from support import ROOT

FRAMES, HEIGHT, WIDTH = 3, 70, 98


def _bench():
    spec = importlib.util.spec_from_file_location("vs_official", ROOT / "bench" / "vs_official.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_vs_official_times_both_and_fourrc_answers_equal_the_official(tmp_path, monkeypatch, capsys):
    reference, python = oracle()
    monkeypatch.chdir(ROOT)
    out = tmp_path / "result.json"
    argv = [
        "--reference", str(reference), "--python", python,
        "--frames", str(FRAMES), "--height", str(HEIGHT), "--width", str(WIDTH),
        "--repeats", "1", "--threads", "1", "--head-precisions", "fp32",
        "--cache", str(ROOT / ".cache" / "test-vs-official"), "--json", str(out),
    ]  # fmt: skip
    assert _bench().main(argv) == 0
    res = json.loads(out.read_text())
    f = res["fourrc"]["fp32"]
    assert f["frames_identical"] and f["processed_size_matches"]
    assert f["image_size"] == [HEIGHT, WIDTH] and f["pairs"] == FRAMES - 1  # source 0 to every other frame
    # the answers are the official outputs (fourrc stores its latents as fp16)
    diffs = f["max_rel_diff_vs_official"]
    assert {"depth", "points", "extrinsics", "motion"} <= set(diffs)
    assert all(0 <= d < 1e-3 for d in diffs.values()), diffs
    # both sides timed in the same run, and the ratio is theirs
    assert res["official_forward_s"] > 0 and res["fourrc_query_s"] > 0
    assert abs(res["ratio"] - res["fourrc_query_s"] / res["official_forward_s"]) < 1e-6 * max(1.0, res["ratio"])
    assert "fourrc vs the official 4RC forward" in capsys.readouterr().out
