"""Property tests the fuzzing called for (hypothesis): invariants that hold for every input, not
only for the examples a schemathesis run happens to draw.

- a latent record with any byte changed never decodes into other numbers (the checksum case
  behind "a corrupt frame is a miss");
- request numbers are strict: a JSON boolean is never a frame index or a pixel (schemathesis
  found `true` accepted as 1);
- frame sampling stays inside its window and its budget, in order, for any timestamps;
- tenant scoping: storage ids of different tenants never collide and always give back the
  public id;
- the token bucket never grants more than its burst plus its rate times the time elapsed.
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from fourrc.model.latent import FrameLatent, LatentFormatError
from fourrc.server.api.schemas import QueryPair, TracksRequest
from fourrc.server.ingest.decode import Sampling, select_frames
from fourrc.server.ingest.identity import public_id, storage_id
from fourrc.server.limits import MemoryTokenBucket

SETTINGS = settings(max_examples=200, deadline=None)


def _frame(dtype: str) -> bytes:
    rng = np.random.default_rng(0)
    dim = 8
    frame = FrameLatent(
        patch_tokens=rng.standard_normal((4, 2, 3, dim)).astype(np.float32),
        camera_token=rng.standard_normal(dim).astype(np.float32),
        time_token=rng.standard_normal((4, dim)).astype(np.float32),
        preset="tiny",
        index=3,
        timestamp=0.25,
        patch_grid=(2, 3),
        image_size=(28, 42),
        model_hash="m",
    )
    return frame.to_bytes(dtype=dtype)


BLOBS = {d: _frame(d) for d in ("float16", "float32")}


@SETTINGS
@given(dtype=st.sampled_from(sorted(BLOBS)), data=st.data())
def test_a_changed_latent_record_never_decodes_into_other_numbers(dtype, data):
    blob = bytearray(BLOBS[dtype])
    original = FrameLatent.from_bytes(bytes(blob))
    position = data.draw(st.integers(0, len(blob) - 1))
    value = data.draw(st.integers(0, 255).filter(lambda v: v != blob[position]))
    blob[position] = value
    try:
        got = FrameLatent.from_bytes(bytes(blob))
    except LatentFormatError:
        return  # detected: the store treats it as a miss
    for name in ("patch_tokens", "camera_token", "time_token"):  # or an unused byte: same numbers
        assert np.array_equal(getattr(got, name), getattr(original, name), equal_nan=True), (position, name)
    assert (got.index, got.timestamp, got.patch_grid, got.image_size) == (
        original.index,
        original.timestamp,
        original.patch_grid,
        original.image_size,
    )


@SETTINGS
@given(st.data())
def test_booleans_and_strings_are_never_numbers_in_request_bodies(data):
    bad = data.draw(st.one_of(st.booleans(), st.text(max_size=3), st.none()))
    where = data.draw(st.sampled_from(["source", "target", "target_time", "point", "targets"]))
    if where == "source" or bad is not None:
        with pytest.raises(ValidationError):
            if where in ("source", "target", "target_time"):
                QueryPair.model_validate({"source": 0, where: bad})
            elif where == "point":
                TracksRequest.model_validate({"source": 0, "points": [[bad, 1.0]]})
            else:
                TracksRequest.model_validate({"source": 0, "points": [[1.0, 1.0]], "targets": [bad]})
    ok = QueryPair.model_validate({"source": 1, "target": 2, "target_time": 3})  # ints are numbers
    assert ok.target_time == 3.0


@SETTINGS
@given(
    gaps=st.lists(st.floats(1e-3, 2.0), min_size=1, max_size=300),
    max_frames=st.integers(1, 64),
    mode=st.sampled_from(["uniform", "stride", "fps"]),
    k=st.integers(1, 10),
    start=st.floats(0, 5),
    span=st.one_of(st.none(), st.floats(0.01, 50)),
)
def test_sampling_stays_in_its_window_and_budget(gaps, max_frames, mode, k, start, span):
    t = np.cumsum(gaps) - gaps[0]
    sampling = Sampling(
        max_frames=max_frames,
        stride=k if mode == "stride" else None,
        fps=k / 2 if mode == "fps" else None,
        start=start,
        end=None if span is None else start + span,
    )
    keep = select_frames(t, sampling)
    assert keep.size <= max_frames
    assert np.all(np.diff(keep) > 0)  # strictly increasing: no frame twice, in time order
    if keep.size:
        assert t[keep].min() >= start - 1e-9
        if span is not None:
            assert t[keep].max() <= start + span + 1e-9
    in_window = np.sum((t >= start - 1e-9) & (t <= (np.inf if span is None else start + span) + 1e-9))
    assert (keep.size == 0) == (in_window == 0)  # something in the window is always sampled


TENANTS = st.text(st.characters(min_codepoint=33, max_codepoint=126), min_size=0, max_size=20)


@SETTINGS
@given(a=TENANTS, b=TENANTS, vid=st.text("0123456789abcdef", min_size=32, max_size=32))
def test_tenant_scoped_storage_ids(a, b, vid):
    assert public_id(storage_id(vid, a)) == vid
    if a != b:
        assert storage_id(vid, a) != storage_id(vid, b)
    assert storage_id(vid, "") == vid  # the open server keeps the public id


@SETTINGS
@given(rate=st.floats(0.1, 100), burst=st.integers(1, 50), steps=st.lists(st.floats(0, 2.0), min_size=1, max_size=200))
def test_the_token_bucket_never_grants_more_than_burst_plus_rate_times_time(rate, burst, steps):
    now = [0.0]
    bucket = MemoryTokenBucket(rate, burst, clock=lambda: now[0])

    async def run():
        granted = 0
        for dt in steps:
            now[0] += dt
            wait = await bucket.take("t")
            granted += wait == 0
            assert wait >= 0
        return granted

    granted = asyncio.run(run())
    assert granted <= burst + rate * now[0] + 1e-6
    assert granted >= min(len(steps), burst)  # the burst itself is always granted
