"""``Client`` / ``Video`` (blocking) and ``AsyncClient`` / ``AsyncVideo`` (asyncio).

Both pairs are thin drivers of the shared core in :mod:`fourrc.client._base`: request building,
parsing, error mapping and retries live there; this module only performs the sends and sleeps.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import httpx

from ._base import (
    NOT_GIVEN,
    UPLOAD_CHUNK,
    ProgressFn,
    _BaseClient,
    _Call,
    _is_event_stream,
    _Send,
    _Sleep,
    _SSEDecoder,
    _Waiter,
)
from .errors import APIConnectionError, APIStatusError
from .types import (
    Cameras,
    Geometry,
    Limits,
    ModelInfo,
    Motion,
    PointMap,
    QueryResult,
    Readiness,
    Tracks,
    VideoStatus,
)

try:  # anyio comes with httpx; it makes the async client work under trio as well
    from anyio import sleep as _async_sleep
except ImportError:  # pragma: no cover
    from asyncio import sleep as _async_sleep

DEFAULT_POLL_INTERVAL_S = 0.5
LIST_PAGE = 1000  # the server's largest GET /videos page

__all__ = ["Client", "AsyncClient", "Video", "AsyncVideo"]


# ==========================================================================================
# blocking
# ==========================================================================================
class Video(VideoStatus):
    """A video on the server: its status fields (see :class:`~fourrc.client.types.VideoStatus`)
    and the queries on it.  Get one from :meth:`Client.upload` or :meth:`Client.get_video`.

    Example::

        with Client() as client:
            video = client.upload("clip.mp4", max_frames=16).wait()
            depth = video.geometry(0).depth          # (H, W) float32
    """

    _client: Client

    def refresh(self) -> Video:
        """Re-read the status from the server (in place); returns self.

        Example::

            print(video.refresh().status, video.progress)
        """
        self._update(self._client._run(self._client._refresh_call(self.id)))
        return self

    def wait(
        self,
        timeout: float | None = None,
        on_progress: Callable[[Video], Any] | None = None,
        poll_interval: float = DEFAULT_POLL_INTERVAL_S,
        *,
        use_events: bool = True,
    ) -> Video:
        """Block until the video is ready; returns self (updated).

        Follows the server-sent event stream ``GET /videos/{id}/events`` and falls back to
        polling ``GET /videos/{id}`` every ``poll_interval`` seconds when the stream is not
        available.  ``on_progress(video)`` is called on each status change.  Raises
        :class:`~fourrc.client.VideoFailedError` (with the server's reason) when the encode
        fails, and :class:`~fourrc.client.WaitTimeoutError` after ``timeout`` seconds.

        Example::

            video.wait(timeout=600, on_progress=lambda v: print(v.stage, f"{v.progress:.0%}"))
        """
        w = _Waiter(self, timeout, on_progress)
        if self.is_terminal and w.update(self.raw):
            return self
        if use_events and self._client._wait_events(self, w):
            return self
        while True:
            if w.update(self._client._run(self._client._refresh_call(self.id))):
                return self
            if w.expired():
                raise w.timeout_error()
            time.sleep(w.poll_sleep(poll_interval))

    def geometry(
        self, frame: int, fields: str | Sequence[str] | None = None, *, scale: float | None = None
    ) -> Geometry:
        """Geometry of ``frame``: by default ``depth``, ``depth_conf``, ``extrinsics``,
        ``intrinsics`` and ``points``; ``fields`` selects others (``rays``, ``ray_conf``, the
        aliases ``camera``, ``geometry``, ``all``).  ``scale`` (1, 0.5 or 0.25; default 1): every
        map at (H // k, W // k) for scale 1/k, the intrinsics in pixels of those maps.

        Example::

            g = video.geometry(0, fields=["depth", "camera"])
            print(g.depth.shape, g.extrinsics)
            small = video.geometry(0, scale=0.25)  # (H // 4, W // 4) maps, cheaper
        """
        return self._client._run(self._client._geometry_call(self.id, frame, fields, scale))

    def motion(
        self,
        source: int,
        target: int | None = None,
        *,
        target_time: float | None = None,
        fields: str | Sequence[str] | None = None,
        scale: float | None = None,
    ) -> Motion:
        """Motion of ``source``'s pixels to frame ``target`` (or to ``target_time`` seconds,
        snapped to the nearest frame): ``motion`` ΔP (H, W, 3), ``motion_conf`` and
        ``points_target`` unless ``fields`` says otherwise; ``scale`` as in :meth:`geometry`
        (the motion head decodes the full frame, its ΔP is resampled to the scaled grid).

        Example::

            m = video.motion(0, 5)
            print(m.target_time, abs(m.motion).max())
        """
        return self._client._run(self._client._motion_call(self.id, source, target, target_time, fields, scale))

    def points(
        self,
        source: int,
        target: int | None = None,
        *,
        target_time: float | None = None,
        scale: float | None = None,
    ) -> PointMap:
        """The world point map P_i(τ) of frame ``source`` at the target's time: the base points
        when the target is the source (or omitted), else points + motion; ``scale`` as in
        :meth:`geometry` (a quarter of the points per side at 0.25).

        Example::

            video.points(0).to_ply("frame0.ply")
            video.points(0, 7).to_ply("frame0_at_7.ply")
        """
        return self._client._run(self._client._points_call(self.id, source, target, target_time, scale))

    def query(
        self, pairs: Iterable[Any], fields: str | Sequence[str] | None = None, *, scale: float | None = None
    ) -> list[QueryResult]:
        """A batch of pairs in one request (``POST /query``), answered with batched head calls.
        Each pair is ``(source, target)``, a source index, or a dict
        ``{"source": i, "target": j}`` / ``{"source": i, "target_time": seconds}``; ``scale``
        (as in :meth:`geometry`) applies to every pair.

        Example::

            results = video.query([(0, t) for t in range(video.frame_count)], fields="motion")
        """
        return self._client._run(self._client._batch_call(self.id, pairs, fields, scale))

    def tracks(self, source: int, xy: Any, targets: Iterable[int] | None = None, coords: str = "processed") -> Tracks:
        """3D trajectories of pixels ``xy`` (K, 2) = (x, y) of frame ``source`` at ``targets``
        (default: every frame).  ``coords="source"`` takes decoded-video pixels instead of
        processed-frame pixels.

        Example::

            from fourrc.client import pixel_grid
            tr = video.tracks(0, pixel_grid(video.image_size, 8))
            tr.to_ply("tracks.ply")
        """
        return self._client._run(self._client._tracks_call(self.id, source, xy, targets, coords))

    def frame_image(self, index: int, format: str = "png") -> bytes:
        """Frame ``index`` as the encoder saw it: PNG (exact) or JPEG bytes.

        Example::

            open("frame0.png", "wb").write(video.frame_image(0))
        """
        return self._client._run(self._client._frame_call(self.id, index, format))

    def export(
        self,
        path: str,
        format: str = "glb",
        *,
        target: int | None = None,
        stride: int = 1,
        min_confidence: float | None = None,
    ):
        """The whole video's coloured points and cameras in another tool's format:

        - ``glb``: every frame's points at the time of frame ``target`` (each at its own time when
          None), coloured, with the camera frustums (needs trimesh: ``fourrc[export]``);
        - ``ply``: the same points, coloured, with their confidence;
        - ``colmap``: folder ``path`` with a COLMAP text model (``cameras.txt``, ``images.txt``,
          ``points3D.txt``) and ``images/``;
        - ``nerfstudio``: folder ``path`` with ``transforms.json`` and ``images/``;
        - ``rrd``: a Rerun recording on the timelines ``time`` and ``frame``: each frame's camera,
          image, depth and points at its own time, tracks of a 12x16 grid of frame 0's pixels,
          and the camera path (needs rerun-sdk: ``fourrc[rerun]``; no ``target``).

        A bad format, or a ``target`` with ``rrd``, raises ``InvalidExport`` (a ``ValueError``)
        and a missing library ``ExportUnavailable`` (an ``ImportError``), before any query.
        ``stride`` keeps every stride-th pixel of each point map; ``min_confidence`` drops points
        below it.  World = frame 0's camera (GLB: in glTF's y-up axes).  Returns the path.

        Example::

            video.export("scene.glb", target=0, stride=2)
        """
        from .exports import plan_export, write_export

        plan = plan_export(format, self.frame_count, self.image_size, target)
        results = self.query(plan.pairs, fields=plan.fields)
        images = [self.frame_image(i) for i in range(self.frame_count)] if plan.images else []
        tracks = self.tracks(0, plan.track_xy) if plan.track_xy is not None else None
        return write_export(format, path, results, self.cameras(), images, stride, min_confidence, tracks)

    def cameras(self) -> Cameras:
        """Every frame's extrinsics (world-to-camera) and intrinsics.

        Example::

            cams = video.cameras()
            print(cams.centers)          # (S, 3) camera centres, world = frame 0's camera
        """
        return self._client._run(self._client._cameras_call(self.id))

    def delete(self) -> None:
        """Delete the video and its cached latents.

        Example::

            video.delete()
        """
        self._client._run(self._client._delete_call(self.id))


class Client(_BaseClient):
    """Blocking client of a fourrc server.

    ``base_url`` defaults to ``$FOURRC_BASE_URL`` or http://127.0.0.1:8000; ``api_key`` to
    ``$FOURRC_API_KEY`` (sent as ``Authorization: Bearer``); ``timeout`` is seconds or an
    ``httpx.Timeout`` (default 60 s, 5 s to connect); 429/502/503/504 answers and connection
    errors are retried ``max_retries`` times with exponential backoff and jitter, honouring
    ``Retry-After``.  ``http_client`` injects your own ``httpx.Client`` (not closed by us).

    Example::

        from fourrc.client import Client

        with Client("http://127.0.0.1:8000") as client:
            video = client.upload("clip.mp4", max_frames=16, resolution=252).wait()
            video.points(0).to_ply("frame0.ply")
    """

    _is_async = False
    _video_cls = Video

    def _make_http(self) -> httpx.Client:
        return httpx.Client(timeout=self.timeout)

    # -- the driver: the only I/O ------------------------------------------------------------
    def _send(self, action: _Send) -> tuple[httpx.Response | None, Exception | None]:
        try:
            response = self._http.send(action.request, stream=action.stream)
            if action.stream and not response.is_success:
                try:
                    response.read()
                finally:
                    response.close()
            return response, None
        except httpx.RequestError as exc:
            return None, exc

    def _run(self, call: _Call) -> Any:
        plan = self._plan(call)
        try:
            action = next(plan)
            while True:
                if isinstance(action, _Sleep):
                    time.sleep(action.seconds)
                    action = plan.send(None)
                else:
                    action = plan.send(self._send(action))
        except StopIteration as stop:
            return stop.value

    def _wait_events(self, video: Video, w: _Waiter) -> bool:
        """Follow the event stream; True once ready, False when polling must take over."""
        try:
            response = self._run(self._events_call(video.id, w.events_read_timeout()))
        except (APIStatusError, APIConnectionError):
            return False  # polling takes over (and raises the real error, if there is one)
        try:
            if not _is_event_stream(response):
                return False
            decoder = _SSEDecoder()
            for line in response.iter_lines():
                event = decoder.feed(line)
                if event is not None and w.handle_event(*event, response):
                    return True
                if w.expired():
                    raise w.timeout_error()
            return False
        except httpx.TimeoutException:
            if w.expired():
                raise w.timeout_error() from None
            return False
        except httpx.TransportError:
            return False
        finally:
            response.close()

    # -- public API --------------------------------------------------------------------------
    def upload(
        self,
        video: Any,
        *,
        max_frames: int | None = None,
        stride: int | None = None,
        fps: float | None = None,
        start: float | None = None,
        end: float | None = None,
        resolution: int | None = None,
        on_progress: ProgressFn | None = None,
        content_type: str | None = None,
        chunk_size: int = UPLOAD_CHUNK,
    ) -> Video:
        """Upload a video (a path, bytes, or a binary file object) and queue its encode; returns
        the :class:`Video` at once (``.wait()`` for it to be ready).  The file is streamed as the
        raw body (Content-Type from the suffix, else application/octet-stream);
        ``on_progress(bytes_sent, total)`` reports the upload.  Sampling: ``max_frames`` spread
        uniformly, or every ``stride``-th frame, or ``fps`` by real timestamps, within
        [``start``, ``end``] seconds; ``resolution`` is the processed long side in pixels.
        The same file with the same settings gets the same id (and no second encode).

        Example::

            video = client.upload("clip.mp4", max_frames=8,
                                  on_progress=lambda sent, total: print(sent, "/", total))
        """
        return self._run(
            self._upload_call(
                video,
                max_frames=max_frames,
                stride=stride,
                fps=fps,
                start=start,
                end=end,
                resolution=resolution,
                on_progress=on_progress,
                content_type=content_type,
                chunk_size=chunk_size,
            )
        )

    def get_video(self, video_id: str) -> Video:
        """The video with this id (its status).  Raises NotFoundError, or GoneError when its
        cache was evicted or expired.

        Example::

            video = client.get_video(video_id)
        """
        return self._run(self._get_video_call(video_id))

    def delete_video(self, video_id: str) -> None:
        """Delete a video by id (works for evicted videos too).  :class:`NotFoundError` for an
        unknown id, except on a retry after an attempt whose answer was lost (it deleted the
        video): that 404 means done.

        Example::

            client.delete_video(video_id)
        """
        self._run(self._delete_call(video_id))

    def list_videos(self, limit: int | None = None, offset: int = 0) -> list[Video]:
        """Your videos (this API key's tenant), newest first: ``limit`` of them from ``offset``, or
        with ``limit=None`` all of them (fetched a page of :data:`LIST_PAGE` at a time, up to the
        ``total`` the server reports).

        Example::

            for video in client.list_videos():
                print(video.id, video.status)
        """
        out: list[Video] = []
        while limit is None or len(out) < limit:
            want = LIST_PAGE if limit is None else min(LIST_PAGE, limit - len(out))
            page, total = self._run(self._list_call(want, offset + len(out)))
            out += page
            if not page or offset + len(out) >= total:
                break
        return out

    def limits(self) -> Limits:
        """The server's limits (``GET /limits``): upload bytes, frames, resolution, batch sizes, rates.

        Example::

            print(client.limits().max_upload_bytes)
        """
        return self._run(self._limits_call())

    def model_info(self) -> ModelInfo:
        """The model the server answers with (``GET /model``).

        Example::

            print(client.model_info().preset)
        """
        return self._run(self._model_call())

    def readiness(self) -> Readiness:
        """``GET /readyz`` (not retried): whether the model, heads and stores are ready.

        Example::

            r = client.readiness(); print(r.ready, r.checks)
        """
        return self._run(self._readiness_call())

    def with_options(self, *, timeout: Any = NOT_GIVEN, max_retries: int | None = None) -> Client:
        """A client sharing this one's connection pool with other timeout or retry settings.

        Example::

            client.with_options(max_retries=0).get_video(video_id)
        """
        return type(self)(**self._copy_kwargs(timeout, max_retries))

    def close(self) -> None:
        """Close the connection pool (unless it was injected)."""
        if self._owns_http:
            self._http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


# ==========================================================================================
# asyncio
# ==========================================================================================
class AsyncVideo(VideoStatus):
    """The async :class:`Video`: the same fields, and the same methods as coroutines.

    Example::

        async with AsyncClient() as client:
            video = await (await client.upload("clip.mp4")).wait()
            g = await video.geometry(0)
    """

    _client: AsyncClient

    async def refresh(self) -> AsyncVideo:
        """See :meth:`Video.refresh`.  Example: ``await video.refresh()``."""
        self._update(await self._client._run(self._client._refresh_call(self.id)))
        return self

    async def wait(
        self,
        timeout: float | None = None,
        on_progress: Callable[[AsyncVideo], Any] | None = None,
        poll_interval: float = DEFAULT_POLL_INTERVAL_S,
        *,
        use_events: bool = True,
    ) -> AsyncVideo:
        """See :meth:`Video.wait`.  Example: ``await video.wait(timeout=600)``."""
        w = _Waiter(self, timeout, on_progress)
        if self.is_terminal and w.update(self.raw):
            return self
        if use_events and await self._client._wait_events(self, w):
            return self
        while True:
            if w.update(await self._client._run(self._client._refresh_call(self.id))):
                return self
            if w.expired():
                raise w.timeout_error()
            await _async_sleep(w.poll_sleep(poll_interval))

    async def geometry(
        self, frame: int, fields: str | Sequence[str] | None = None, *, scale: float | None = None
    ) -> Geometry:
        """See :meth:`Video.geometry`.  Example: ``(await video.geometry(0)).depth``."""
        return await self._client._run(self._client._geometry_call(self.id, frame, fields, scale))

    async def motion(
        self,
        source: int,
        target: int | None = None,
        *,
        target_time: float | None = None,
        fields: str | Sequence[str] | None = None,
        scale: float | None = None,
    ) -> Motion:
        """See :meth:`Video.motion`.  Example: ``await video.motion(0, target_time=0.5)``."""
        return await self._client._run(self._client._motion_call(self.id, source, target, target_time, fields, scale))

    async def points(
        self,
        source: int,
        target: int | None = None,
        *,
        target_time: float | None = None,
        scale: float | None = None,
    ) -> PointMap:
        """See :meth:`Video.points`.  Example: ``(await video.points(0, 3)).to_ply("p.ply")``."""
        return await self._client._run(self._client._points_call(self.id, source, target, target_time, scale))

    async def query(
        self, pairs: Iterable[Any], fields: str | Sequence[str] | None = None, *, scale: float | None = None
    ) -> list[QueryResult]:
        """See :meth:`Video.query`.  Example: ``await video.query([(0, 1), (0, 2)])``."""
        return await self._client._run(self._client._batch_call(self.id, pairs, fields, scale))

    async def tracks(
        self, source: int, xy: Any, targets: Iterable[int] | None = None, coords: str = "processed"
    ) -> Tracks:
        """See :meth:`Video.tracks`.  Example: ``await video.tracks(0, [(10, 12)])``."""
        return await self._client._run(self._client._tracks_call(self.id, source, xy, targets, coords))

    async def frame_image(self, index: int, format: str = "png") -> bytes:
        """See :meth:`Video.frame_image`.  Example: ``png = await video.frame_image(0)``."""
        return await self._client._run(self._client._frame_call(self.id, index, format))

    async def export(
        self,
        path: str,
        format: str = "glb",
        *,
        target: int | None = None,
        stride: int = 1,
        min_confidence: float | None = None,
    ):
        """See :meth:`Video.export`.  Example: ``await video.export("scene.glb", target=0)``."""
        from .exports import plan_export, write_export

        plan = plan_export(format, self.frame_count, self.image_size, target)
        results = await self.query(plan.pairs, fields=plan.fields)
        images = [await self.frame_image(i) for i in range(self.frame_count)] if plan.images else []
        tracks = await self.tracks(0, plan.track_xy) if plan.track_xy is not None else None
        return write_export(format, path, results, await self.cameras(), images, stride, min_confidence, tracks)

    async def cameras(self) -> Cameras:
        """See :meth:`Video.cameras`.  Example: ``(await video.cameras()).extrinsics``."""
        return await self._client._run(self._client._cameras_call(self.id))

    async def delete(self) -> None:
        """See :meth:`Video.delete`.  Example: ``await video.delete()``."""
        await self._client._run(self._client._delete_call(self.id))


class AsyncClient(_BaseClient):
    """Async client of a fourrc server: the same options and methods as :class:`Client`, as
    coroutines (``upload`` also accepts an async iterable of bytes, sent as a one-shot stream).

    Example::

        import asyncio
        from fourrc.client import AsyncClient

        async def main():
            async with AsyncClient() as client:
                video = await client.upload("clip.mp4", max_frames=8)
                await video.wait()
                print((await video.cameras()).extrinsics.shape)

        asyncio.run(main())
    """

    _is_async = True
    _video_cls = AsyncVideo

    def _make_http(self) -> httpx.AsyncClient:
        return httpx.AsyncClient(timeout=self.timeout)

    # -- the driver: the only I/O ------------------------------------------------------------
    async def _send(self, action: _Send) -> tuple[httpx.Response | None, Exception | None]:
        try:
            response = await self._http.send(action.request, stream=action.stream)
            if action.stream and not response.is_success:
                try:
                    await response.aread()
                finally:
                    await response.aclose()
            return response, None
        except httpx.RequestError as exc:
            return None, exc

    async def _run(self, call: _Call) -> Any:
        plan = self._plan(call)
        try:
            action = next(plan)
            while True:
                if isinstance(action, _Sleep):
                    await _async_sleep(action.seconds)
                    action = plan.send(None)
                else:
                    action = plan.send(await self._send(action))
        except StopIteration as stop:
            return stop.value

    async def _wait_events(self, video: AsyncVideo, w: _Waiter) -> bool:
        """See :meth:`Client._wait_events`."""
        try:
            response = await self._run(self._events_call(video.id, w.events_read_timeout()))
        except (APIStatusError, APIConnectionError):
            return False
        try:
            if not _is_event_stream(response):
                return False
            decoder = _SSEDecoder()
            async for line in response.aiter_lines():
                event = decoder.feed(line)
                if event is not None and w.handle_event(*event, response):
                    return True
                if w.expired():
                    raise w.timeout_error()
            return False
        except httpx.TimeoutException:
            if w.expired():
                raise w.timeout_error() from None
            return False
        except httpx.TransportError:
            return False
        finally:
            await response.aclose()

    # -- public API --------------------------------------------------------------------------
    async def upload(
        self,
        video: Any,
        *,
        max_frames: int | None = None,
        stride: int | None = None,
        fps: float | None = None,
        start: float | None = None,
        end: float | None = None,
        resolution: int | None = None,
        on_progress: ProgressFn | None = None,
        content_type: str | None = None,
        chunk_size: int = UPLOAD_CHUNK,
    ) -> AsyncVideo:
        """See :meth:`Client.upload`.  Example: ``video = await client.upload("clip.mp4")``."""
        return await self._run(
            self._upload_call(
                video,
                max_frames=max_frames,
                stride=stride,
                fps=fps,
                start=start,
                end=end,
                resolution=resolution,
                on_progress=on_progress,
                content_type=content_type,
                chunk_size=chunk_size,
            )
        )

    async def get_video(self, video_id: str) -> AsyncVideo:
        """See :meth:`Client.get_video`.  Example: ``await client.get_video(video_id)``."""
        return await self._run(self._get_video_call(video_id))

    async def delete_video(self, video_id: str) -> None:
        """See :meth:`Client.delete_video`.  Example: ``await client.delete_video(video_id)``."""
        await self._run(self._delete_call(video_id))

    async def list_videos(self, limit: int | None = None, offset: int = 0) -> list[AsyncVideo]:
        """Your videos, newest first (see :meth:`Client.list_videos`)."""
        out: list[AsyncVideo] = []
        while limit is None or len(out) < limit:
            want = LIST_PAGE if limit is None else min(LIST_PAGE, limit - len(out))
            page, total = await self._run(self._list_call(want, offset + len(out)))
            out += page
            if not page or offset + len(out) >= total:
                break
        return out

    async def limits(self) -> Limits:
        """The server's limits (see :meth:`Client.limits`)."""
        return await self._run(self._limits_call())

    async def model_info(self) -> ModelInfo:
        """See :meth:`Client.model_info`.  Example: ``await client.model_info()``."""
        return await self._run(self._model_call())

    async def readiness(self) -> Readiness:
        """See :meth:`Client.readiness`.  Example: ``(await client.readiness()).ready``."""
        return await self._run(self._readiness_call())

    def with_options(self, *, timeout: Any = NOT_GIVEN, max_retries: int | None = None) -> AsyncClient:
        """See :meth:`Client.with_options`."""
        return type(self)(**self._copy_kwargs(timeout, max_retries))

    async def close(self) -> None:
        """Close the connection pool (unless it was injected)."""
        if self._owns_http:
            await self._http.aclose()

    aclose = close

    async def __aenter__(self) -> AsyncClient:
        return self

    async def __aexit__(self, *exc: Any) -> None:
        await self.close()
