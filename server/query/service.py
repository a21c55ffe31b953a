"""The query service: reads only the cached frames a request needs and runs only the heads.

The encoder never runs here.  Frames come from the hot-frame cache or the latent store (one
round trip for all frames of a request); head calls go through the per-head batchers, so
concurrent requests share ONNX Runtime calls.

Every answer is in the world frame of frame 0's camera (the paper's; ``fourrc.model.world_frame``):
the heads answer in the encoder's reference view, and the answers are re-expressed with frame 0's
camera, decoded once per video from the cached camera tokens (the ``cams`` extra, hot-cached).

At scale 1/k (``scale=``, :mod:`fourrc.server.query.scale`) the geometry comes from the scaled
geometry head, and the motion head's full-resolution ΔP is resampled to the same grid.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass

import numpy as np

from fourrc import arrays
from fourrc.model.latent import FrameLatent, LatentFormatError
from fourrc.model.world_frame import rebase_extrinsics, rebase_outputs
from fourrc.server import timing
from fourrc.server.errors import NotReady, Unavailable, Unprocessable, model_mismatch, unknown_video, video_gone
from fourrc.server.heads.batcher import DirectHead, HeadBatcher, Overloaded
from fourrc.server.ingest.identity import public_id
from fourrc.server.jobs.records import ACTIVE, JobStore
from fourrc.server.query.fields import GEOMETRY_FIELDS, MOTION_FIELDS
from fourrc.server.query.sampling import bilinear, grid_coordinates, resize_align_corners
from fourrc.server.query.scale import output_size
from fourrc.server.store import HotFrameCache, LatentStore, StoreUnavailable, VideoGone, VideoMeta
from fourrc.server.store.frame_images import decode_png, image_name

# The hot cache's slot for a video's camera-head outputs (its frames' latents are slots 0..N-1).
CAMERAS_SLOT = -1


@dataclass
class HeadBatchers:
    """The batchers of the heads a deployment has (motion is None for a geometry-only model).
    ``geometry_scaled`` answers every scale < 1: its calls of different scales have inputs of
    different shapes, which the batcher never merges."""

    geometry: HeadBatcher
    camera: DirectHead
    motion: HeadBatcher | None
    geometry_scaled: HeadBatcher | None = None


class QueryService:
    def __init__(
        self,
        store: LatentStore,
        jobs: JobStore,
        heads: HeadBatchers,
        hot_cache: HotFrameCache,
        metrics=None,
        max_track_points: int = 4096,
        max_batch_pairs: int = 256,
        model_hash: str = "",
    ):
        self.store = store
        self.model_hash = model_hash  # the heads' checkpoint: a video of another one answers 409
        self.jobs = jobs
        self.heads = heads
        self.hot = hot_cache
        self.metrics = metrics
        self.max_track_points = max_track_points
        self.max_batch_pairs = max_batch_pairs

    # -- the video and its frames ------------------------------------------------------------
    async def meta(self, video_id: str) -> VideoMeta:
        """The committed video, or the documented miss: 404 unknown, 409 not ready or encoded by
        another model (``model_mismatch``), 410 gone."""
        meta = await self.store.get_meta(video_id)
        if meta is not None:
            if self.model_hash and meta.model_hash != self.model_hash:
                raise model_mismatch(video_id, meta.model_hash, self.model_hash)
            return meta
        record = await self.jobs.get(video_id)
        if self.metrics is not None:
            self.metrics.cache_misses.inc()
        if record is None:
            raise unknown_video(video_id)
        pid = public_id(video_id)
        if record.status in ACTIVE:
            raise NotReady(
                f"video {pid} is {record.status} ({record.progress:.0%}); wait until it is ready",
                video_id=pid,
                status=record.status,
            )
        if record.status == "failed":
            raise NotReady(
                f"video {pid} failed to encode: {record.error}",
                code="encode_failed",
                video_id=pid,
                status="failed",
                error_code=record.error_code,
            )
        raise video_gone(video_id)

    def frame_index(self, meta: VideoMeta, index: int, what: str = "frame") -> int:
        if not 0 <= index < meta.n_frames:
            raise Unprocessable(
                f"{what} {index} is out of range: the video has frames 0..{meta.n_frames - 1}",
                code="frame_out_of_range",
            )
        return index

    def nearest_frame(self, meta: VideoMeta, seconds: float) -> int:
        ts = np.asarray(meta.timestamps)
        if not (ts[0] - 0.5 <= seconds <= ts[-1] + 0.5):  # half a second of slack at either end
            raise Unprocessable(
                f"target_time {seconds}s is outside the video ({ts[0]:.3f}-{ts[-1]:.3f}s)", code="frame_out_of_range"
            )
        return int(np.argmin(np.abs(ts - seconds)))

    async def frames(self, meta: VideoMeta, indices: list[int]) -> dict[int, FrameLatent]:
        with timing.measure("fetch"):
            return await self._frames(meta, indices)

    async def _frames(self, meta: VideoMeta, indices: list[int]) -> dict[int, FrameLatent]:
        out: dict[int, FrameLatent] = {}
        missing = []
        for i in dict.fromkeys(indices):
            hit = self.hot.get(meta.video_id, meta.generation, i)
            if hit is not None:
                out[i] = hit
            else:
                missing.append(i)
        if self.metrics is not None and len(out):
            self.metrics.cache_hits.labels(tier="hot").inc(len(out))
        if missing:
            try:
                blobs = await self.store.read_frames(meta, missing)
            except VideoGone as exc:
                raise video_gone(meta.video_id) from exc
            for i, blob in zip(missing, blobs):
                try:
                    frame = FrameLatent.from_bytes(blob)
                except LatentFormatError as exc:  # corrupt in the store: a miss, never wrong numbers
                    await self._drop_corrupt(meta)
                    raise video_gone(meta.video_id) from exc
                self.hot.put(meta.video_id, meta.generation, i, frame, len(blob))
                out[i] = frame
            if self.metrics is not None:
                self.metrics.cache_hits.labels(tier="store").inc(len(missing))
                self.metrics.hot_cache_bytes.set(self.hot.nbytes)
        return out

    async def _drop_corrupt(self, meta: VideoMeta) -> None:
        """A record failed its checksum: the whole video is dropped (410 from now on) and must be
        uploaded again; nothing is ever answered from it."""
        if self.metrics is not None:
            self.metrics.corrupt_frames.inc()
        self.hot.drop_video(meta.video_id)
        try:
            await self.store.delete(meta.video_id)
        except StoreUnavailable:
            pass

    async def _call(self, head: HeadBatcher, feeds: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        try:
            return await head(feeds)
        except Overloaded as exc:
            raise Unavailable(f"{exc}; retry shortly", retry_after_s=1) from exc

    # -- head calls --------------------------------------------------------------------------
    async def _with_first_camera(
        self, head: HeadBatcher, feeds: dict[str, np.ndarray], meta: VideoMeta
    ) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """The head's outputs on ``feeds`` and frame 0's extrinsic, read beside the call; when the
        cameras are hot-cached (every query after a video's first) no task is made for it."""
        cached = self._cached_cameras(meta)
        if cached is not None:
            return await self._call(head, feeds), cached["extrinsics"][0]
        return await gather_or_cancel(self._call(head, feeds), self.first_camera(meta))

    async def geometry(
        self, meta: VideoMeta, frames: list[FrameLatent], divisor: int = 1, keep: set[str] | None = None
    ) -> dict[str, np.ndarray]:
        """The geometry head's outputs for ``frames`` (only those in ``keep``, if given), in frame 0's
        camera, at scale 1/divisor (every map (H // k, W // k), the intrinsics in its pixels)."""
        # Tokens go to the head as cached (fp16): its session casts them in the head's thread.
        feeds = {
            "patch_tokens": np.stack([f.patch_tokens for f in frames]),
            "camera_token": np.stack([f.camera_token for f in frames]),
        }
        head = self.heads.geometry
        if divisor != 1:
            if self.heads.geometry_scaled is None:
                raise Unprocessable("this server's heads answer scale 1 only", code="invalid_scale")
            head = self.heads.geometry_scaled
            # only the shape of output_grid is read; it carries the batch dim so that the batcher
            # can split and merge it with the tokens
            feeds["output_grid"] = np.zeros((len(frames), *output_size(meta.image_size, divisor)), np.uint8)
        out, first = await self._with_first_camera(head, feeds, meta)
        if keep is not None:  # what is not answered is not re-expressed either
            out = {k: v for k, v in out.items() if k in keep}
        return rebase_outputs(out, first)

    async def motion(
        self, meta: VideoMeta, sources: list[FrameLatent], targets: list[FrameLatent]
    ) -> dict[str, np.ndarray]:
        """ΔP of each (source, target) pair, in frame 0's camera."""
        if self.heads.motion is None or any(t.time_token is None for t in targets):
            raise Unprocessable(
                "this model has no motion head (a geometry-only checkpoint): motion queries are not available",
                code="motion_unavailable",
            )
        feeds = {
            "source_tokens": np.stack([f.patch_tokens for f in sources]),
            "target_tokens": np.stack([f.patch_tokens for f in targets]),
            "target_time_token": np.stack([f.time_token for f in targets]),
        }
        out, first = await self._with_first_camera(self.heads.motion, feeds, meta)
        return rebase_outputs(out, first)

    # -- queries -----------------------------------------------------------------------------
    async def query_pairs(
        self, meta: VideoMeta, pairs: list[tuple[int, int]], fields: tuple[str, ...], divisor: int = 1
    ) -> list[dict]:
        """Answers for (source, target) frame pairs, computed with batched head calls: one
        geometry call over the distinct sources and one motion call over the moving pairs; every
        map at scale 1/divisor."""
        moving = [k for k, (s, t) in enumerate(pairs) if s != t]
        want_motion = any(f in MOTION_FIELDS for f in fields)
        sources = sorted({s for s, _ in pairs})
        needed_geo = (
            any(f in GEOMETRY_FIELDS for f in fields)
            or "points_target" in fields
            or (want_motion and len(moving) < len(pairs))
        )  # motion_conf at tau = t_i is depth_conf
        heads_run = needed_geo or (want_motion and bool(moving))  # else only colours: no latent is read
        needed = set(sources) | ({t for k, (_, t) in enumerate(pairs) if k in moving} if want_motion else set())
        frames = await self.frames(meta, sorted(needed)) if heads_run else {}
        keep = {f for f in fields if f in GEOMETRY_FIELDS}
        keep |= {"points"} if "points_target" in fields else set()
        keep |= {"depth_conf"} if want_motion and len(moving) < len(pairs) else set()
        geo_task = self.geometry(meta, [frames[s] for s in sources], divisor, keep) if needed_geo else None
        mot_task = (
            self.motion(meta, [frames[pairs[k][0]] for k in moving], [frames[pairs[k][1]] for k in moving])
            if want_motion and moving
            else None
        )
        colors_task = gather_or_cancel(*(self.frame_rgb(meta, s) for s in sources)) if "colors" in fields else None
        geo, mot, rgb = await gather_or_cancel(geo_task, mot_task, colors_task)
        size = output_size(meta.image_size, divisor)
        if divisor != 1:  # the motion head decodes the full frame; its maps join the geometry's grid
            if mot is not None:
                mot = {k: resize_align_corners(mot[k], size) for k in ("motion", "motion_conf")}
            if rgb is not None:
                rgb = [nearest_pixels(image, size) for image in rgb]
        row_of = {s: r for r, s in enumerate(sources)}
        motion_row = {k: r for r, k in enumerate(moving)}
        results = []
        for k, (s, t) in enumerate(pairs):
            out: dict[str, np.ndarray] = {}
            if rgb is not None:
                out["colors"] = rgb[row_of[s]]
            if geo is not None:
                g = {name: v[row_of[s]] for name, v in geo.items()}
                out.update({f: g[f] for f in fields if f in GEOMETRY_FIELDS})
            if want_motion:
                if s == t:  # zero by definition (paper §3.1); the head is not run
                    delta = np.zeros((*size, 3), np.float32)
                    conf = g["depth_conf"]
                else:
                    delta = mot["motion"][motion_row[k]]
                    conf = mot["motion_conf"][motion_row[k]]
                if "motion" in fields:
                    out["motion"] = delta
                if "motion_conf" in fields:
                    out["motion_conf"] = conf
                if "points_target" in fields:
                    out["points_target"] = g["points"] + delta
            results.append({"source": s, "target": t, "target_time": meta.timestamps[t], "fields": out})
        return results

    async def tracks(self, meta: VideoMeta, source: int, xy: np.ndarray, targets: list[int], chunk: int = 8) -> dict:
        """3D trajectories of pixels ``xy`` (K, 2) of frame ``source`` at each target frame,
        in world coordinates: (T, K, 3), with confidence (T, K)."""
        H, W = meta.image_size
        if xy.shape[0] > self.max_track_points:
            raise Unprocessable(
                f"{xy.shape[0]} points requested; the limit is {self.max_track_points}", code="too_many_points"
            )
        if xy.size and (xy.min() < 0 or (xy[:, 0] > W - 1).any() or (xy[:, 1] > H - 1).any()):
            raise Unprocessable(
                f"points must lie inside the processed frame: 0 <= x <= {W - 1}, 0 <= y <= {H - 1}",
                code="point_out_of_range",
            )
        frames = await self.frames(meta, sorted({source, *targets}))
        moving = [r for r, t in enumerate(targets) if t != source]
        delta = np.zeros((len(targets), xy.shape[0], 3), np.float32)  # ΔP at each point, 0 at the source
        conf = np.empty((len(targets), xy.shape[0]), np.float32)
        # Dense motion per target, sampled and dropped chunk by chunk as each chunk's call returns:
        # memory stays bounded by the chunks in flight (at most TRACK_CHUNKS_IN_FLIGHT, enough to
        # keep the batcher busy), not by all targets' dense maps, and a long video's chunks do not
        # fill the head's queue (which refused them with 503 beyond max_queue targets).
        in_flight = asyncio.Semaphore(TRACK_CHUNKS_IN_FLIGHT)

        async def sample(rows: list[int]) -> None:
            async with in_flight:
                out = await self.motion(meta, [frames[source]] * len(rows), [frames[targets[r]] for r in rows])
            delta[rows] = bilinear(out["motion"], xy)
            conf[rows] = bilinear(out["motion_conf"], xy)

        # The base points' geometry call runs beside the motion calls (as in query_pairs): ΔP does
        # not depend on it, and the two heads are separate sessions.
        (geo, rgb), *_ = await gather_or_cancel(
            gather_or_cancel(
                self.geometry(meta, [frames[source]], keep={"points", "depth_conf"}), self.frame_rgb(meta, source)
            ),
            *(sample(moving[c : c + chunk]) for c in range(0, len(moving), chunk)),
        )
        base = bilinear(geo["points"], xy)[0].astype(np.float32)  # (K, 3)
        tracks = base[None] + delta
        still = [r for r, t in enumerate(targets) if t == source]
        conf[still] = bilinear(geo["depth_conf"], xy)[0]
        nearest = np.rint(xy).astype(np.int64)  # the colour of the pixel nearest each point
        return {
            "source": source,
            "targets": targets,
            "target_times": [meta.timestamps[t] for t in targets],
            "points": xy.astype(np.float32),
            "tracks": tracks,
            "confidence": conf,
            "colors": rgb[nearest[:, 1], nearest[:, 0]],
        }

    async def cameras(self, meta: VideoMeta) -> dict:
        """Every frame's extrinsics (in frame 0's camera) and intrinsics."""
        raw = await self._raw_cameras(meta)
        return {
            "extrinsics": rebase_extrinsics(raw["extrinsics"], raw["extrinsics"][0]),
            "intrinsics": raw["intrinsics"],
            "timestamps": np.asarray(meta.timestamps, np.float64),
            "reference_view": meta.reference_view,
        }

    async def first_camera(self, meta: VideoMeta) -> np.ndarray:
        """Frame 0's world-to-camera extrinsic (3, 4) in the encoder's reference-view frame."""
        return (await self._raw_cameras(meta))["extrinsics"][0]

    def _cached_cameras(self, meta: VideoMeta) -> dict[str, np.ndarray] | None:
        """:meth:`_raw_cameras` if the hot cache holds it, else None."""
        return self.hot.get(meta.video_id, meta.generation, CAMERAS_SLOT)

    async def _raw_cameras(self, meta: VideoMeta) -> dict[str, np.ndarray]:
        """The camera head on every frame's camera token (the encoder's frame), hot-cached."""
        cached = self._cached_cameras(meta)
        if cached is None:
            blob = await self._read_extra(meta, "cams")
            try:
                tokens = arrays.unpack(blob).astype(np.float32)
                if tokens.ndim != 2 or tokens.shape[0] != meta.n_frames:
                    raise ValueError(f"camera tokens of shape {tokens.shape}")
            except Exception as exc:
                await self._drop_corrupt(meta)
                raise video_gone(meta.video_id) from exc
            size = np.asarray(meta.image_size, np.int64)  # (2,) [H, W], one value for the whole video
            cached = await self._call(self.heads.camera, {"camera_token": tokens, "image_size": size})
            self.hot.put(meta.video_id, meta.generation, CAMERAS_SLOT, cached, sum(v.nbytes for v in cached.values()))
        return cached

    async def _read_extra(self, meta: VideoMeta, name: str) -> bytes:
        try:
            return await self.store.read_extra(meta, name)
        except VideoGone as exc:
            raise video_gone(meta.video_id) from exc

    async def frame_png(self, meta: VideoMeta, index: int) -> bytes:
        """Frame ``index`` as the encoder saw it, PNG (``store.frame_images``)."""
        return await self._read_extra(meta, image_name(self.frame_index(meta, index)))

    async def frame_rgb(self, meta: VideoMeta, index: int) -> np.ndarray:
        """Frame ``index`` as the encoder saw it, (H, W, 3) uint8 RGB."""
        blob = await self.frame_png(meta, index)
        try:
            return decode_png(blob)
        except ValueError as exc:  # corrupt in the store: a miss, never wrong colours
            await self._drop_corrupt(meta)
            raise video_gone(meta.video_id) from exc


def nearest_pixels(image: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """``image`` (H, W, C) at the pixels nearest the (Ho, Wo) grid's align-corners positions:
    the colours of a scaled answer's points are pixels the encoder saw, not blends."""
    H, W = image.shape[:2]
    rows = np.rint(grid_coordinates(H, size[0])).astype(np.int64)
    cols = np.rint(grid_coordinates(W, size[1])).astype(np.int64)
    return image[rows[:, None], cols[None, :]]


# /tracks: motion-head calls of one request in flight at once (chunks of 8 targets each).
TRACK_CHUNKS_IN_FLIGHT = 2


async def gather_or_cancel(*aws):
    """``asyncio.gather``, except that when one fails (or the caller is cancelled) the others are
    cancelled too: their head calls leave the batchers' queues instead of running for nobody.
    A ``None`` entry gives ``None``; a lone awaitable is awaited in place (a task per awaitable
    costs a query a few event-loop steps)."""
    given = [a for a in aws if a is not None]
    if len(given) <= 1:
        result = await given[0] if given else None
        return [result if a is not None else None for a in aws]
    tasks = [asyncio.ensure_future(a) for a in given]
    try:
        results = iter(await asyncio.gather(*tasks))
    except BaseException:
        for t in tasks:
            t.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
        raise
    return [next(results) if a is not None else None for a in aws]
