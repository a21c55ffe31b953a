"""The loader: manifest checks (stale / foreign / broken exports are refused), session settings,
input handling and concurrent ``run`` calls, on real ONNX Runtime sessions."""

from __future__ import annotations

import json
import shutil
import threading

import numpy as np
import pytest

from fourrc.export import IncompleteExportError, StaleExportError, load_heads
from fourrc.export.manifest import MANIFEST_NAME

pytestmark = pytest.mark.slow


@pytest.fixture
def export_copy(fp32_export, tmp_path):
    dst = tmp_path / "copy"
    shutil.copytree(fp32_export, dst)
    return dst


def test_foreign_checkpoint_is_refused(fp32_export, tiny_model):
    _, info = tiny_model
    other = "0" * 64
    with pytest.raises(StaleExportError) as exc:
        load_heads(fp32_export, checkpoint_hash=other, warmup=False)
    msg = str(exc.value)
    assert info.hash in msg and other in msg and "fourrc heads" in msg


def test_stale_manifest_format_is_refused(export_copy, tiny_model):
    path = export_copy / MANIFEST_NAME
    m = json.loads(path.read_text())
    m["format_version"] = 0
    path.write_text(json.dumps(m))
    with pytest.raises(StaleExportError, match="format version"):
        load_heads(export_copy, checkpoint_hash=tiny_model[1].hash, warmup=False)


def test_missing_or_truncated_model_file_is_refused(export_copy, tiny_model):
    (export_copy / "motion.onnx").unlink()
    with pytest.raises(IncompleteExportError, match="motion.onnx"):
        load_heads(export_copy, checkpoint_hash=tiny_model[1].hash, warmup=False)
    data = (export_copy / "geometry.onnx").read_bytes()
    (export_copy / "geometry.onnx").write_bytes(data[: len(data) // 2])
    shutil.copy(export_copy / "camera.onnx", export_copy / "motion.onnx")  # wrong size too
    with pytest.raises(IncompleteExportError):
        load_heads(export_copy, warmup=False)


def test_not_an_export_folder(tmp_path):
    with pytest.raises(IncompleteExportError, match="manifest"):
        load_heads(tmp_path)


def test_session_settings(heads, tiny_model):
    assert heads.checkpoint_hash == tiny_model[1].hash
    assert set(heads.sessions()) == {"geometry", "geometry_scaled", "camera", "motion"}
    assert heads.scale_divisors == (1, 2, 4)
    for s in heads.sessions().values():
        opts = s.session.get_session_options()
        assert opts.intra_op_num_threads == 2
        assert opts.inter_op_num_threads == 1
        assert opts.get_session_config_entry("session.intra_op.allow_spinning") == "0"
        assert s.providers[-1] == "CPUExecutionProvider"
    assert heads.geometry.input_names == ("patch_tokens", "camera_token")
    assert heads.geometry_scaled.input_names == ("patch_tokens", "camera_token", "output_grid")
    assert heads.camera.input_names == ("camera_token", "image_size")
    assert heads.motion.input_names == ("source_tokens", "target_tokens", "target_time_token")
    assert heads.motion.output_names == ("motion", "motion_conf")


def test_explicit_providers_and_default_threads(fp32_export):
    from fourrc.export.runtime import machine_cores

    h = load_heads(fp32_export, providers=["CPUExecutionProvider"], warmup=False)
    assert h.providers == ("CPUExecutionProvider",)
    assert h.geometry.session.get_session_options().intra_op_num_threads == machine_cores()


def test_inputs_are_checked_and_fp16_is_cast(heads, make_latents):
    lat = make_latents(2, 4, 5)
    feeds = {"patch_tokens": lat["patch_tokens"], "camera_token": lat["camera_token"]}
    with pytest.raises(ValueError, match="missing"):
        heads.geometry.run({"patch_tokens": lat["patch_tokens"]})
    with pytest.raises(ValueError, match="unexpected"):
        heads.geometry.run({**feeds, "extra": lat["camera_token"]})
    with pytest.raises(ValueError, match="shape"):
        heads.geometry.run({**feeds, "camera_token": lat["camera_token"][:, :100]})
    small = make_latents(1, 2, 5)
    with pytest.raises(ValueError, match="minimum 3"):
        heads.geometry.run({"patch_tokens": small["patch_tokens"], "camera_token": small["camera_token"]})
    # fp16 latents (what the store holds) are accepted and equal the fp32 run on the same values.
    half = {k: v.astype(np.float16) for k, v in feeds.items()}
    got16 = heads.geometry.run(half)
    ref = heads.geometry.run({k: v.astype(np.float32) for k, v in half.items()})
    for k in ref:
        assert got16[k].dtype == np.float32
        np.testing.assert_array_equal(got16[k], ref[k])


def test_concurrent_runs_match_sequential(heads, make_latents):
    inputs = [make_latents(1, 3 + i % 3, 4 + i % 2, seed=i) for i in range(6)]
    feeds = [
        {
            "source_tokens": x["patch_tokens"],
            "target_tokens": x["target_tokens"],
            "target_time_token": x["target_time_token"],
        }
        for x in inputs
    ]
    expected = [heads.motion.run(f) for f in feeds]
    results: dict[tuple[int, int], dict] = {}
    errors: list[BaseException] = []

    def worker(t: int) -> None:
        try:
            for r in range(2):
                for i in range(t % 2, len(feeds), 2):
                    results[(t, r, i)] = heads.motion.run(feeds[i])
        except BaseException as exc:  # noqa: BLE001
            errors.append(exc)

    threads = [threading.Thread(target=worker, args=(t,)) for t in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 4 * 2 * 3
    for (_, _, i), out in results.items():
        for k in ("motion", "motion_conf"):
            np.testing.assert_allclose(out[k], expected[i][k], rtol=1e-6, atol=1e-7)


def test_half_to_float_equals_numpy_on_every_half():
    from fourrc.export.runtime import half_to_float

    every = np.arange(1 << 16, dtype=np.uint16).view(np.float16)  # zeros, subnormals, inf, NaN
    got, want = half_to_float(every), every.astype(np.float32)
    assert got.dtype == np.float32 and got.shape == every.shape
    finite = ~np.isnan(want)
    np.testing.assert_array_equal(got[finite].view(np.uint32), want[finite].view(np.uint32))  # signed zeros too
    assert np.isnan(got[~finite]).all()
    strided = every.reshape(256, 256)[:, ::3]  # not contiguous
    np.testing.assert_array_equal(half_to_float(strided), strided.astype(np.float32))
    assert half_to_float(np.zeros((0, 4), np.float16)).shape == (0, 4)
