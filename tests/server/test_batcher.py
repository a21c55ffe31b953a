"""Micro-batching of head calls on a real ONNX Runtime session: concurrent requests share one
call, different patch grids never mix, and a full queue refuses with Overloaded."""

from __future__ import annotations

import asyncio
import time

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from onnx import TensorProto, helper

from fourrc.server.heads.batcher import HeadBatcher, Overloaded, pixel_budget

pytestmark = pytest.mark.anyio


def affine_session(folder, dims: list[str]) -> ort.InferenceSession:
    """y = 2 * x + 1 over ``dims``, every dim dynamic."""
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, dims)
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, dims)
    two = helper.make_tensor("two", TensorProto.FLOAT, [], [2.0])
    one = helper.make_tensor("one", TensorProto.FLOAT, [], [1.0])
    graph = helper.make_graph(
        [helper.make_node("Mul", ["x", "two"], ["t"]), helper.make_node("Add", ["t", "one"], ["y"])],
        "affine",
        [x],
        [y],
        initializer=[two, one],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    path = folder / "affine.onnx"
    onnx.save(model, path)
    return ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """The affine map over (B, h, w, C)."""
    return affine_session(tmp_path_factory.mktemp("onnx"), ["B", "h", "w", "C"])


class Counting:
    def __init__(self, session):
        self.session, self.batches, self.order = session, [], []

    def __call__(self, feeds):
        self.batches.append(feeds["x"].shape[0])
        self.order.append(float(feeds["x"].reshape(-1)[0]))  # which request ran: its first value
        (y,) = self.session.run(None, feeds)
        return {"y": y}


async def test_concurrent_requests_share_one_call_and_get_their_own_rows(session):
    run = Counting(session)
    batcher = HeadBatcher("affine", run, max_batch=8, max_wait_ms=20)
    xs = [np.full((1, 2, 3, 4), i, np.float32) for i in range(6)]
    outs = await asyncio.gather(*(batcher({"x": x}) for x in xs))
    assert run.batches == [6] and batcher.calls == 1
    for i, out in enumerate(outs):
        assert out["y"].shape == (1, 2, 3, 4) and np.all(out["y"] == 2 * i + 1)


async def test_batches_respect_max_batch_and_never_mix_grids(session):
    run = Counting(session)
    batcher = HeadBatcher("affine", run, max_batch=4, max_wait_ms=20)
    reqs = [np.full((1, 2, 3, 4), i, np.float32) for i in range(6)] + [np.full((2, 5, 1, 4), 9, np.float32)]
    outs = await asyncio.gather(*(batcher({"x": x}) for x in reqs))
    assert sorted(run.batches) == [2, 2, 4]  # 4 + 2 of grid (2,3), 2 of grid (5,1)
    assert outs[-1]["y"].shape == (2, 5, 1, 4) and np.all(outs[-1]["y"] == 19)
    assert all(np.all(o["y"] == 2 * i + 1) for i, o in enumerate(outs[:6]))


async def test_each_request_records_its_calls_and_wait_in_its_own_server_timing(session):
    """A merged call counts whole for every request in it; a request of 3 chunks adds up its 3
    calls; the wait for the head is the queue entry; outside a request nothing is recorded."""
    from fourrc.server import timing

    def slow(feeds):
        time.sleep(0.03)
        return Counting(session)(feeds)

    batcher = HeadBatcher("affine", slow, max_batch=4, max_wait_ms=20)

    async def request(n: int) -> timing.Timings:
        timing.CURRENT.set(timing.Timings())  # each task has its own context, as each HTTP request
        await batcher({"x": np.zeros((n, 1, 1, 1), np.float32)})
        return timing.CURRENT.get()

    a, b = await asyncio.gather(request(1), request(1))
    assert batcher.calls == 1  # one merged call, timed once, recorded for both
    assert a.seconds["affine"] == b.seconds["affine"] >= 0.03
    assert 0.02 <= a.seconds["queue"] < 0.03 + 0.02  # the batcher's 20 ms wait for companions
    (big,) = await asyncio.gather(request(10))  # chunks of 4, 4, 2
    assert batcher.calls == 4 and big.seconds["affine"] >= 3 * 0.03
    assert timing.CURRENT.get() is None
    await batcher({"x": np.zeros((1, 1, 1, 1), np.float32)})  # no request: nothing to record into
    assert timing.parse("fetch;dur=1.50, affine;dur=30.25, total;dur=40") == {
        "fetch": 1.5,
        "affine": 30.25,
        "total": 40.0,
    }


def _held(session, max_queue: int):
    """A batcher of one item per call whose calls wait until ``release`` is set."""
    import threading

    release = threading.Event()
    run = Counting(session)

    def slow(feeds):
        release.wait(10)
        return run(feeds)

    return HeadBatcher("affine", slow, max_batch=1, max_wait_ms=0, max_queue=max_queue), release, run


async def test_full_queue_is_refused(session):
    batcher, release, run = _held(session, max_queue=2)
    x = np.zeros((1, 1, 1, 1), np.float32)
    first = asyncio.create_task(batcher({"x": x}))  # running
    await asyncio.sleep(0.05)
    queued = [asyncio.create_task(batcher({"x": x})) for _ in range(2)]
    await asyncio.sleep(0.01)
    with pytest.raises(Overloaded):
        await batcher({"x": x})
    release.set()
    await asyncio.gather(first, *queued)
    assert len(run.batches) == 3


async def test_errors_reach_every_request_of_the_batch(session):
    batcher = HeadBatcher("affine", Counting(session), max_batch=8, max_wait_ms=10)
    bad = {"x": np.zeros((1, 2), np.float32)}  # wrong rank: ORT raises
    results = await asyncio.gather(batcher(bad), batcher(bad), return_exceptions=True)
    assert all(isinstance(r, Exception) for r in results)
    ok = await batcher({"x": np.ones((1, 1, 1, 1), np.float32)})  # the batcher keeps working
    assert ok["y"].item() == 3.0


async def test_a_request_larger_than_max_batch_runs_in_chunks(session):
    """One call's memory grows with its batch: 20 items at max_batch 8 run as 8 + 8 + 4 and come
    back as one answer, in order (they ran as one call of 20)."""
    run = Counting(session)
    batcher = HeadBatcher("affine", run, max_batch=8, max_wait_ms=0, max_queue=64)
    x = np.arange(20, dtype=np.float32).reshape(20, 1, 1, 1)
    out = await batcher({"x": x})
    assert run.batches == [8, 8, 4]
    np.testing.assert_array_equal(out["y"], 2 * x + 1)


async def test_a_large_request_is_admitted_under_steady_load_and_shares_the_head(session):
    """A request of more items than max_queue was refused whenever anything else waited (under
    steady load: always), and an admitted one queued all its chunks at once, ahead of everything
    that came after.  Now it needs room for its first chunk only, keeps two chunks queued, and
    requests that arrive meanwhile run between its chunks."""
    batcher, release, run = _held(session, max_queue=4)
    x = np.full((1, 1, 1, 1), -1, np.float32)
    busy = [asyncio.create_task(batcher({"x": x}))]  # running
    await asyncio.sleep(0.05)
    busy.append(asyncio.create_task(batcher({"x": x})))  # waiting: the head is not idle
    await asyncio.sleep(0.01)
    large = np.arange(10, dtype=np.float32).reshape(10, 1, 1, 1)  # more than max_queue
    big = asyncio.create_task(batcher({"x": large}))
    await asyncio.sleep(0.01)
    assert batcher.depth == 3  # the waiting request and two chunks of the large one
    late = asyncio.create_task(batcher({"x": np.full((1, 1, 1, 1), 100, np.float32)}))
    await asyncio.sleep(0.01)
    release.set()
    out = await asyncio.wait_for(big, 10)
    np.testing.assert_array_equal(out["y"], 2 * large + 1)
    late_out = await late
    await asyncio.gather(*busy)
    assert late_out["y"].item() == 201.0 and len(run.batches) == 13
    # the late request ran right after the two chunks queued before it, not after all ten
    assert run.order == [-1.0, -1.0, 0.0, 1.0, 100.0, *map(float, range(2, 10))]


async def test_a_cancelled_request_leaves_the_queue_and_does_not_run(session):
    """A client that goes away (or a failed sibling call) while its request waits: the request
    is withdrawn, frees its place in the queue, and ONNX Runtime never runs it."""
    batcher, release, run = _held(session, max_queue=2)
    x = np.zeros((1, 1, 1, 1), np.float32)
    first = asyncio.create_task(batcher({"x": x}))  # running
    await asyncio.sleep(0.05)
    gone = asyncio.create_task(batcher({"x": np.zeros((3, 1, 1, 1), np.float32)}))  # fills the queue
    await asyncio.sleep(0.01)
    assert batcher.depth == 2  # its first two chunks (the third waits for a place)
    with pytest.raises(Overloaded):
        await batcher({"x": x})
    gone.cancel()
    await asyncio.sleep(0.01)
    assert batcher.depth == 0
    live = asyncio.create_task(batcher({"x": x}))  # was refused while the cancelled one counted
    release.set()
    await asyncio.gather(first, live)
    assert run.batches == [1, 1]  # the cancelled request's 3 items never ran


class BrokenMetrics:
    """A metrics backend that fails after a call has run (outside the ONNX Runtime call)."""

    class _Family:
        def labels(self, **_):
            return self

        def set(self, _):
            pass

        def inc(self):
            raise MemoryError("metrics backend broke")

    head_queue_depth = head_calls = _Family()


async def test_a_failure_outside_the_head_call_reaches_the_waiters(session):
    """Anything failing in the batcher after taking a batch (here the metrics; a merge out of
    memory likewise) must not kill the drainer: every waiter of the batch gets the error."""
    batcher = HeadBatcher("affine", Counting(session), max_batch=8, max_wait_ms=10, metrics=BrokenMetrics())
    x = np.ones((1, 1, 1, 1), np.float32)
    results = await asyncio.wait_for(asyncio.gather(batcher({"x": x}), batcher({"x": x}), return_exceptions=True), 5)
    assert all(isinstance(r, MemoryError) for r in results), results


async def test_a_failed_call_cancels_its_siblings():
    """/tracks runs one motion call per chunk of targets: when one is refused (503), the others
    are cancelled (and so withdrawn from the batcher) instead of running for nobody."""
    from fourrc.server.query.service import gather_or_cancel

    cancelled = []

    async def waiting():
        try:
            await asyncio.sleep(10)
        except asyncio.CancelledError:
            cancelled.append(True)
            raise

    async def refused():
        await asyncio.sleep(0.01)
        raise Overloaded("full")

    with pytest.raises(Overloaded):
        await asyncio.wait_for(gather_or_cancel(waiting(), waiting(), refused()), 5)
    assert cancelled == [True, True]


@pytest.fixture(scope="module")
def token_session(tmp_path_factory):
    """The affine map over patch tokens (B, L, h, w, C)."""
    return affine_session(tmp_path_factory.mktemp("onnx"), ["B", "L", "h", "w", "C"])


def test_pixel_budget_counts_each_items_maps():
    budget = pixel_budget(100_000, "x", 14)
    assert budget({"x": np.zeros((1, 4, 14, 18, 2))}) == 2  # 196 x 252 = 49392 pixels an item
    assert budget({"x": np.zeros((1, 4, 6, 8, 2))}) == 10  # 84 x 112 = 9408
    assert budget({"x": np.zeros((1, 4, 37, 37, 2))}) == 1  # over budget alone: still one item


async def test_the_pixel_budget_caps_merged_batches_and_chunks_per_grid(token_session):
    """Large grids merge and chunk by the budget, small ones up to max_batch, and every request
    gets its own rows back."""
    run = Counting(token_session)
    batcher = HeadBatcher("affine", run, max_batch=4, max_wait_ms=20, max_items=pixel_budget(3 * 28 * 28, "x", 14))
    big = [np.full((1, 1, 2, 2, 3), i, np.float32) for i in range(5)]  # 28 x 28 pixels: 3 a call
    small = [np.full((1, 1, 1, 1, 3), 10 + i, np.float32) for i in range(6)]  # 14 x 14: max_batch 4
    outs = await asyncio.gather(*(batcher({"x": x}) for x in big + small))
    assert sorted(run.batches) == [2, 2, 3, 4]
    assert all(np.all(o["y"] == 2 * x + 1) for o, x in zip(outs, big + small))

    run.batches.clear()
    x = np.arange(7, dtype=np.float32).reshape(7, 1, 1, 1, 1) * np.ones((1, 1, 2, 2, 3), np.float32)
    out = await batcher({"x": x})
    assert run.batches == [3, 3, 1]
    np.testing.assert_array_equal(out["y"], 2 * x + 1)
