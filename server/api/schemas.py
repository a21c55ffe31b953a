"""Request and response models (they are the OpenAPI spec; see openapi/openapi.json).

Array fields are documented as nested lists (JSON); with ``Accept: application/msgpack`` each
array is instead a map ``{dtype, shape, data}`` with raw little-endian bytes.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema

Array = list[Any]  # an N-d array as nested lists (JSON) or {dtype, shape, data} (msgpack)
# Request numbers are strict: `true` is not a frame index, nor "3" a pixel (no lax coercion).
StrictIndex = Annotated[int, Field(strict=True, ge=0)]
StrictNumber = Annotated[float, Field(strict=True, allow_inf_nan=False)]


class Error(BaseModel):
    error: str = Field(description="machine-readable error code, e.g. not_found, gone, too_large")
    message: str = Field(description="what went wrong and what to do about it")
    request_id: str | None = Field(None, description="the request's X-Request-ID (also in the server's log lines)")
    model_config = ConfigDict(extra="allow")


class Preprocessing(BaseModel):
    """How a video's frames become network input: the checkpoint's own rules."""

    name: Literal["4rc", "da3"] = Field(
        description="4rc: the released 4RC's (Pillow LANCZOS/BICUBIC long-side resize, centre crop of each side to a "
        "multiple of 14, pixels in [0, 1]); da3: DA3's (OpenCV long-side resize, sides rounded to multiples of 14, "
        "ImageNet normalisation)"
    )
    resize: Literal["crop", "round"]
    normalization: Literal["unit", "imagenet"]
    resolution: int = Field(description="long side of the processed frames, px")
    max_frames: int | None = Field(None, description="frames sampled from a video when the upload names none")


class ModelInfo(BaseModel):
    hash: str = Field(description="checkpoint hash (part of every video id)")
    preset: str
    trained: bool = Field(description="false for the untrained stand-in model")
    motion: bool = Field(description="whether the model has a motion head")
    format: str | None = Field(None, description="checkpoint layout: fourrc, 4rc (released), da3 or random")
    head_precision: Literal["fp32", "int8"] = Field(
        "fp32", description="numerics of the ONNX heads answering queries (FOURRC_HEAD_PRECISION)"
    )
    preprocessing: Preprocessing | None = Field(None, description="the pre-processing this model's videos get")
    scales: list[float] = Field(
        [1.0], description="the output scales queries may ask for (`scale`): 1, and 0.5 and 0.25 with scaled heads"
    )


class VideoStatus(BaseModel):
    id: str
    status: Literal["queued", "encoding", "ready", "failed", "expired"] = Field(
        description="expired: was ready, and its cached latents outlived expires_at (queries answer 410; "
        "upload it again)"
    )
    stage: str = Field(description="queued, decoding, encoding, storing, done or failed")
    progress: float = Field(ge=0, le=1)
    error: str | None = Field(None, description="why the encode failed (or why the last attempt did)")
    error_code: str | None = Field(
        None,
        description="machine-readable reason of a failed encode (or of the last attempt's, while a retry "
        "waits): the 422 code of a bad video "
        "(undecodable_video, video_too_long, frame_too_large, empty_sampling, ...), store_full, "
        "encode_timeout (the last attempt ran past FOURRC_JOB_TIMEOUT_S), or attempts_exhausted (workers lost "
        "or errors on every attempt)",
    )
    attempts: int = Field(description="encode attempts so far")
    frame_count: int | None = None
    timestamps: list[float] | None = Field(None, description="seconds of each encoded frame")
    image_size: list[int] | None = Field(
        None, description="processed frame size [H, W] (pixel coordinates of every output)"
    )
    patch_grid: list[int] | None = Field(None, description="[h, w] = image_size / 14")
    source_size: list[int] | None = Field(None, description="decoded video frame size [H0, W0]")
    sampling: dict[str, Any]
    resolution: int
    preprocessing: Preprocessing | None = Field(
        None,
        description="how its frames were (or will be) processed; null when the video belongs to another model "
        "than this server's (its queries answer 409 model_mismatch)",
    )
    model: ModelInfo
    upload_bytes: int
    created_at: float
    updated_at: float
    expires_at: float | None = Field(None, description="unix time the cached latents expire")
    encode_seconds: float | None = None


class VideoList(BaseModel):
    videos: list[VideoStatus] = Field(description="the caller's videos, newest first")
    total: int = Field(description="how many videos the caller has in all")
    limit: int
    offset: int


class Limits(BaseModel):
    """The limits this server enforces (each a FOURRC_* setting)."""

    auth_required: bool = Field(description="whether requests need `Authorization: Bearer KEY`")
    max_upload_bytes: int = Field(description="largest upload (413)")
    max_request_bytes: int = Field(description="largest JSON request body (413)")
    max_duration_s: float = Field(description="longest video, seconds (422 video_too_long)")
    max_source_frames: int = Field(description="most frames a video may have before sampling (422 video_too_long)")
    max_source_pixels: int = Field(description="most pixels per decoded frame (422 frame_too_large)")
    max_frames: int = Field(description="most frames a video is encoded with, after sampling (422 too_many_frames)")
    default_max_frames: int
    max_resolution: int = Field(description="largest processed resolution (422 resolution_too_large)")
    min_frame_side: int = Field(
        description="smallest side of a processed frame, px (3 patches; 422 resolution_too_small)"
    )
    default_resolution: int
    max_encodes_per_tenant: int = Field(
        description="videos queued or encoding at once per tenant (429 too_many_encodes; 0 = none)"
    )
    query_rate_per_s: float = Field(description="queries per second per tenant (429 rate_limited; 0 = none)")
    query_burst: int
    max_track_points: int = Field(description="points per /tracks request (422 too_many_points)")
    max_batch_pairs: int = Field(description="pairs per POST /query (422 too_many_pairs)")


class QueryFields(BaseModel):
    """Each present field is an array; which ones depends on ``fields``.  (H, W) is the processed
    frame; at ``scale`` 1/k every map is (Ho, Wo) = (H // k, W // k) instead."""

    depth: Array | None = Field(None, description="(H, W) float32 z-depth, relative scale; (Ho, Wo) at scale < 1")
    depth_conf: Array | None = Field(None, description="(H, W) depth confidence (>= 1)")
    rays: Array | None = Field(
        None, description="(8h, 8w, 6) ray map: world direction then origin; (Ho, Wo, 6) at scale < 1"
    )
    ray_conf: Array | None = Field(None, description="(8h, 8w) ray confidence; (Ho, Wo) at scale < 1")
    extrinsics: Array | None = Field(None, description="(3, 4) world-to-camera [R|t], OpenCV convention")
    intrinsics: Array | None = Field(
        None,
        description="(3, 3) pixel intrinsics of the returned maps: of the processed frame at scale 1, of the "
        "(Ho, Wo) grid at scale < 1 (points are unprojected with them)",
    )
    points: Array | None = Field(None, description="(H, W, 3) base point map P_i in world coordinates")
    motion: Array | None = Field(
        None,
        description="(H, W, 3) displacement ΔP from t_source to t_target, world; at scale < 1 the full-resolution "
        "ΔP resampled to (Ho, Wo)",
    )
    motion_conf: Array | None = Field(None, description="(H, W) motion confidence (= depth_conf when target == source)")
    points_target: Array | None = Field(None, description="(H, W, 3) P_i(τ) = points + motion, world")
    colors: Array | None = Field(
        None,
        description="(H, W, 3) uint8 RGB of the source frame as the encoder saw it: "
        "the colour of each point of points / points_target (at scale < 1 the pixel nearest each grid point)",
    )


class QueryResult(BaseModel):
    video_id: str
    source: int
    target: int = Field(description="the target frame used (target_time is snapped to the nearest frame)")
    target_time: float = Field(description="timestamp of the target frame, seconds")
    requested_time: float | None = Field(None, description="the target_time asked for, if any")
    fields: QueryFields


class QueryPair(BaseModel):
    source: StrictIndex
    target: StrictIndex | None = Field(None, description="target frame index (or give target_time)")
    target_time: StrictNumber | None = Field(None, description="target time in seconds, snapped to the nearest frame")


class BatchQuery(BaseModel):
    video_id: str
    pairs: list[QueryPair] = Field(min_length=1)
    fields: list[str] | None = Field(None, description="as in GET /query; default by pair")
    # Any value is let through to the query's own check, so that every value not served is the
    # documented 422 invalid_scale; the schema says what is served.
    scale: Annotated[Any, WithJsonSchema({"type": "number", "enum": [1, 0.5, 0.25]})] = Field(
        1, description="output resolution of every pair, as in GET /query: 1, 0.5 or 0.25"
    )


class BatchResult(BaseModel):
    video_id: str
    results: list[QueryResult]


class TracksRequest(BaseModel):
    source: StrictIndex = Field(description="frame whose pixels are tracked")
    points: list[tuple[StrictNumber, StrictNumber]] = Field(min_length=1, description="pixels (x, y) = (column, row)")
    targets: list[StrictIndex] | None = Field(None, description="target frames (default: every frame, in order)")
    coords: Literal["processed", "source"] = Field(
        "processed", description="points in processed-frame pixels (image_size) or decoded-video pixels (source_size)"
    )


class TracksResult(BaseModel):
    video_id: str
    source: int
    targets: list[int]
    target_times: list[float]
    points: Array = Field(description="(K, 2) the tracked pixels in processed-frame coordinates")
    tracks: Array = Field(description="(T, K, 3) world positions of each point at each target time")
    confidence: Array = Field(description="(T, K) confidence")
    colors: Array = Field(description="(K, 3) uint8 RGB of the source-frame pixel nearest each point")


class CamerasResult(BaseModel):
    video_id: str
    extrinsics: Array = Field(description="(S, 3, 4) world-to-camera, world = frame 0's camera ([I | 0] for frame 0)")
    intrinsics: Array = Field(description="(S, 3, 3) pixel intrinsics of the processed frames")
    timestamps: Array = Field(description="(S,) seconds")
    reference_view: int = Field(
        description="the frame DA3's reference-view selection made the encoder's reference "
        "(the network's own world frame); every answer is re-expressed in frame 0's camera"
    )
    image_size: list[int]


class Health(BaseModel):
    status: Literal["ok"]


class Readiness(BaseModel):
    ready: bool
    checks: dict[str, str] = Field(description="component -> 'ok' or the reason it is not ready")
    model: ModelInfo | None = None
    mode: Literal["embedded", "redis"]
