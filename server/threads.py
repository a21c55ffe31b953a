"""Blocking work (model load, ONNX export, decode, encode) in daemon threads of its own.

Not the event loop's default executor: a stuck thread must not hold a slot that every
``asyncio.to_thread`` of the process needs, and the interpreter joins the executor's threads at
exit, so a server stopped during a 70 s first-start export or a handed-back encode would wait for
it.  A daemon thread still running inside torch when the interpreter finalizes aborts the process
("terminate called without an active exception", status 134): a process that stops while
:func:`alive` leaves with ``os._exit`` (``fourrc serve``, ``fourrc worker``).
"""

from __future__ import annotations

import asyncio
import contextlib
import threading
from collections.abc import Callable
from typing import Any

PREFIX = "fourrc-thread-"


def run_in_thread(fn: Callable[..., Any], *args: Any, name: str | None = None) -> asyncio.Future:
    """Start ``fn(*args)`` in a daemon thread named ``PREFIX + name``; a future of the running
    loop settles with its result or exception.  Cancelling the future does not stop the thread
    (nothing can): its outcome is then nobody's."""
    loop = asyncio.get_running_loop()
    future = loop.create_future()
    future.add_done_callback(lambda f: f.cancelled() or f.exception())  # unobserved outcome: no warning

    def settle(result, exc) -> None:
        if not future.done():
            future.set_exception(exc) if exc is not None else future.set_result(result)

    def target() -> None:
        try:
            result, exc = fn(*args), None
        except BaseException as e:  # noqa: BLE001 - handed to the awaiting coroutine
            # a Future refuses StopIteration (TypeError in the callback: never settled)
            result, exc = None, (RuntimeError(f"{fn!r} raised StopIteration") if isinstance(e, StopIteration) else e)
        with contextlib.suppress(RuntimeError):  # the loop closed meanwhile
            loop.call_soon_threadsafe(settle, result, exc)

    label = name or getattr(fn, "__name__", "fn")
    threading.Thread(target=target, name=PREFIX + label, daemon=True).start()
    return future


async def in_thread(fn: Callable[..., Any], *args: Any, name: str | None = None) -> Any:
    """Await ``fn(*args)`` run by :func:`run_in_thread` (a cancelled await leaves the thread running)."""
    return await run_in_thread(fn, *args, name=name)


def alive() -> bool:
    """Whether a thread started by :func:`run_in_thread` still runs."""
    return any(t.name.startswith(PREFIX) and t.is_alive() for t in threading.enumerate())
