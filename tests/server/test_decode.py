"""Probing and decoding uploads with OpenCV: real timestamps, sampling modes, bad files."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from support import TEST_DATA

from fourrc.server.errors import Unprocessable
from fourrc.server.ingest.decode import (
    Sampling,
    UndecodableVideo,
    _repair_timestamps,
    _truncated,
    decode,
    probe,
    select_frames,
)
from fourrc.server.ingest.identity import video_id

BIKES = TEST_DATA / "bikes.mp4"  # 250 frames, 25 fps, 10 s


def write_video(path, n=12, fps=10.0, size=(48, 64)):
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (size[1], size[0]))
    for i in range(n):
        frame = np.zeros((*size, 3), np.uint8)
        frame[:, : 4 * (i + 1)] = (0, 0, 255)  # a red bar (BGR) that grows with the frame index
        writer.write(frame)
    writer.release()
    return path


def test_select_frames_modes():
    t = np.arange(100) / 25.0  # 4 s at 25 fps
    uniform = select_frames(t, Sampling(max_frames=5))
    assert uniform.tolist() == [0, 25, 50, 74, 99]
    assert select_frames(t, Sampling(max_frames=200)).tolist() == list(range(100))
    assert select_frames(t, Sampling(max_frames=4, stride=10)).tolist() == [0, 10, 20, 30]
    by_fps = select_frames(t, Sampling(max_frames=50, fps=5.0))
    assert np.allclose(np.diff(t[by_fps]), 0.2) and len(by_fps) == 20
    window = select_frames(t, Sampling(max_frames=3, start=1.0, end=2.0))
    assert t[window].tolist() == [1.0, 1.52, 2.0]
    assert select_frames(t, Sampling(start=10.0)).size == 0


def test_select_frames_uses_real_timestamps_not_a_fixed_rate():
    # variable frame rate: dense at the start, sparse later; fps sampling follows the clock
    t = np.concatenate([np.arange(0, 1, 0.01), 1 + np.arange(0, 2, 0.5)])
    picked = select_frames(t, Sampling(max_frames=100, fps=2.0))
    assert np.allclose(t[picked], [0.0, 0.5, 1.0, 1.5, 2.0, 2.5])


def test_uniform_sampling_spreads_by_time_and_fps_counts_from_start():
    # variable frame rate: 0.0-1.0 s every 0.1 s, then one frame a second to 10 s
    t = np.concatenate([np.arange(11) / 10, np.arange(2.0, 11.0)])
    picked = select_frames(t, Sampling(max_frames=5))  # targets 0, 2.5, 5, 7.5, 10 s
    assert t[picked].tolist() == [0.0, 3.0, 5.0, 8.0, 10.0]  # ties (2.5, 7.5) to the later frame
    dense = select_frames(t, Sampling(max_frames=8))  # several targets nearest one frame: pushed apart
    assert len(set(dense.tolist())) == 8 and np.all(np.diff(dense) > 0) and dense[0] == 0 and dense[-1] == 19
    # fps slots are multiples of 1/f from start, not from the first frame kept
    t10 = np.arange(20) / 10
    assert np.allclose(t10[select_frames(t10, Sampling(fps=3, start=0.05))], [0.1, 0.4, 0.8, 1.1, 1.4, 1.8])


def test_repeated_timestamps_are_repaired_where_they_are_wrong_only():
    ts = np.array([0.0, 0.1, 0.2, 0.2, 0.3, 1.3, 2.3, 2.3])  # a repeat inside, one at the end
    fixed = _repair_timestamps(ts, fps=10.0)
    assert np.allclose(fixed, [0.0, 0.1, 0.2, 0.25, 0.3, 1.3, 2.3, 2.4]) and np.all(np.diff(fixed) > 0)
    assert np.allclose(_repair_timestamps(np.zeros(4), fps=4.0), [0, 0.25, 0.5, 0.75])  # no times at all


def test_a_complete_vfr_matroska_is_not_truncated():
    # OpenCV announces Matroska's frame count as duration x a guessed rate: a complete VFR file has
    # fewer frames but its whole duration; a file cut short is short of both
    assert not _truncated(count=20, span_s=9.9, announced=100, rate=10.0)
    assert _truncated(count=13, span_s=1.2, announced=20, rate=10.0)
    assert not _truncated(count=20, span_s=1.9, announced=20, rate=10.0)
    assert not _truncated(count=5, span_s=0.2, announced=-1, rate=25.0)  # raw stream: nothing announced


@pytest.mark.parametrize(
    "bad", [dict(stride=2, fps=3.0), dict(max_frames=0), dict(fps=-1.0), dict(start=2.0, end=1.0), dict(stride=0)]
)
def test_invalid_sampling_is_422(bad):
    with pytest.raises(Unprocessable):
        Sampling(**bad)


def test_decode_real_video_uniform_and_stride():
    video = decode(BIKES, Sampling(max_frames=6))
    assert video.decoded_frames == 250
    assert video.frames.shape[0] == 6 and video.frames.dtype == np.uint8 and video.frames.shape[-1] == 3
    assert video.source_indices.tolist() == [0, 50, 100, 149, 199, 249]
    assert np.allclose(video.timestamps, video.source_indices / 25.0)
    strided = decode(BIKES, Sampling(max_frames=3, stride=7, start=2.0))
    assert strided.source_indices.tolist() == [50, 57, 64]
    # the frames really are those frames: compare against a direct sequential read
    cap = cv2.VideoCapture(str(BIKES))
    for _ in range(57):
        cap.grab()
    ok, bgr = cap.read()
    assert ok and np.array_equal(strided.frames[1], cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))


def test_decode_applies_the_frame_transform_and_is_rgb(tmp_path):
    path = write_video(tmp_path / "bars.mp4", n=5)
    video = decode(path, Sampling(max_frames=5), frame_transform=lambda f: f[::2, ::2])
    assert video.frames.shape == (5, 24, 32, 3) and video.source_size == (48, 64)
    assert video.frames[0, 10, 0, 0] > 200 and video.frames[0, 10, 0, 2] < 50  # red is channel 0
    red_width = (video.frames[..., 0] > 128).sum(axis=2)[:, 10]
    assert np.all(np.diff(red_width) > 0)  # the bar grows: frames are in order


def test_probe_rejects_non_videos_and_truncated_files(tmp_path):
    text = tmp_path / "notes.txt"
    text.write_bytes(b"this is not a video\n" * 100)
    with pytest.raises(UndecodableVideo):
        probe(text)
    good = write_video(tmp_path / "good.mp4", n=20)
    info = probe(good)
    assert (info.width, info.height, info.frame_count) == (64, 48, 20) and info.duration_s == pytest.approx(1.9)
    for source in (good, BIKES):
        truncated = tmp_path / f"truncated-{source.name}"
        truncated.write_bytes(source.read_bytes()[: source.stat().st_size * 2 // 3])
        with pytest.raises(UndecodableVideo):
            probe(truncated)
    with pytest.raises(Unprocessable):
        probe(BIKES, max_scan_frames=100)


def test_video_id_depends_on_every_input():
    base = video_id("c" * 64, "m1", {"resolution": 252})
    assert base == video_id("c" * 64, "m1", {"resolution": 252})
    others = {
        video_id("d" * 64, "m1", {"resolution": 252}),
        video_id("c" * 64, "m2", {"resolution": 252}),
        video_id("c" * 64, "m1", {"resolution": 168}),
        video_id("c" * 64, "m1", {"resolution": 252}, "t"),
    }
    assert base not in others and len(others) == 4
