"""All server settings, read from ``FOURRC_*`` environment variables (one pydantic-settings class).

``fourrc serve --help`` and the settings table of docs/configuration.md are generated from this class, so a
setting documented here is documented everywhere.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

MiB = 1024 * 1024


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="FOURRC_", extra="ignore")

    # --- deployment -------------------------------------------------------------------------
    host: str = Field("127.0.0.1", description="address `fourrc serve` binds")
    port: int = Field(8000, description="port `fourrc serve` binds")
    redis_url: str | None = Field(
        None,
        description="Redis for latents (and job state unless FOURRC_STATE_REDIS_URL is set); "
        "unset = embedded in-memory store and in-process encode worker",
    )
    state_redis_url: str | None = Field(
        None, description="Redis for job state and the job stream (noeviction); defaults to FOURRC_REDIS_URL"
    )
    embedded_worker: bool | None = Field(
        None, description="run an encode worker inside the API process (default: only without Redis)"
    )
    key_prefix: str = Field("fourrc", description="prefix of every Redis key this deployment writes")

    # --- API keys and tenants ---------------------------------------------------------------
    api_keys: str | None = Field(
        None,
        description="comma-separated `TENANT:KEY` or `TENANT:sha256:HEX` entries; when set (or "
        "FOURRC_API_KEYS_FILE), every endpoint but /healthz and /readyz needs `Authorization: Bearer KEY`; "
        "unset = the server runs open (one anonymous tenant)",
    )
    api_keys_file: Path | None = Field(
        None, description="file of `TENANT:sha256:HEX` lines (`fourrc keys new TENANT` prints one); # comments"
    )
    cors_origins: str | None = Field(
        None,
        description="comma-separated origins browsers may call the API from (CORS), e.g. https://app.example.com; "
        "`*` for any; unset = no cross-origin access",
    )
    metrics_tenants: str | None = Field(
        None,
        description="comma-separated tenants whose keys may read /metrics (deployment-wide figures); "
        "unset = any valid key (403 for other tenants when set)",
    )

    # --- model ------------------------------------------------------------------------------
    checkpoint: str | None = Field(
        None,
        description="model checkpoint: a directory (fourrc, released 4RC or DA3 layout) or `hf:OWNER/NAME` "
        "(e.g. hf:Luo-Yihang/4RC: fetched once, then read from the huggingface_hub cache); default: the shipped model",
    )
    device: Literal["auto", "cpu", "cuda"] = Field(
        "auto",
        description="where the encoder runs (auto = cuda when available; bf16 autocast on CUDA, as the "
        "official bf16-mixed); the heads use ONNX Runtime's CUDA provider when onnxruntime-gpu is installed",
    )
    onnx_cache_dir: Path = Field(
        Path.home() / ".cache" / "fourrc" / "onnx",
        description="where the ONNX heads are exported on first start, keyed by checkpoint hash",
    )
    head_precision: Literal["fp32", "int8"] = Field(
        "fp32",
        description="numerics of the ONNX heads: int8 = static int8 DPT convs (the motion head's "
        "full-resolution output convs stay fp32) and dynamic int8 motion MatMuls (camera fp32) for the CPU, "
        "1.3-2.6x faster; the export measures its error against fp32 and warns above 1 % median (docs/performance.md); made once into FOURRC_ONNX_CACHE_DIR at start, or ahead of time "
        "with `--cache DIR --int8` of the ONNX export command",
    )
    ort_threads: int = Field(
        0,
        ge=0,
        description="ONNX Runtime intra-op threads per head session (inter-op 1).  0 = automatic: half the cores "
        "(at least 1) in a process that also encodes (embedded mode), so that a query never waits for the "
        "encoder's threads, else all cores; on 2 cores with an encode running, 1 + 1 gave 1.8-1.9x the queries/s "
        "of 2 + 2 with 4 clients and held with 32 (docs/performance.md)",
    )
    torch_threads: int = Field(
        0,
        ge=0,
        description="torch threads of the encoder.  0 = automatic: the cores the heads do not take in embedded "
        "mode (see FOURRC_ORT_THREADS), all cores in a `fourrc worker`",
    )

    # --- upload and pre-processing ----------------------------------------------------------
    upload_dir: Path = Field(
        Path("/tmp/fourrc-uploads"),
        description="where uploads are streamed (shared with `fourrc worker`s; embedded servers, which cannot see "
        "each other's jobs, need one each)",
    )
    max_upload_bytes: int = Field(512 * MiB, gt=0, description="largest accepted upload (413 above)")
    stale_upload_s: int = Field(
        3600,
        ge=0,
        description="at start, uploads untouched this long that no live job needs (partial, or their job "
        "never came to be, is gone or ended) are removed from FOURRC_UPLOAD_DIR",
    )
    upload_sweep_s: int = Field(
        600,
        ge=0,
        description="how often FOURRC_UPLOAD_DIR is swept again for such uploads, taking those untouched "
        "for the larger of this and FOURRC_STALE_UPLOAD_S (with Redis; an embedded server's own jobs need no sweep, and "
        "another one's share the folder unseen; 0 = only at start)",
    )
    max_request_bytes: int = Field(1 * MiB, gt=0, description="largest JSON request body, e.g. POST /query (413 above)")
    max_duration_s: float = Field(600.0, gt=0, description="longest accepted video, seconds (422 above)")
    max_source_pixels: int = Field(
        3840 * 2160, gt=0, description="most pixels per decoded video frame, checked before decoding (422 above)"
    )
    default_max_frames: int | None = Field(
        None,
        gt=0,
        description="frames sampled from a video when the upload names none (default: the checkpoint's "
        "rule, 30 for the released 4RC, else 32)",
    )
    max_frames: int = Field(64, gt=0, description="most frames a video may be encoded with (422 above)")
    default_resolution: int | None = Field(
        None, description="long side of the processed frames (default: the checkpoint's training resolution)"
    )
    max_source_frames: int = Field(
        100_000, gt=0, description="frames a video may have before sampling (422 above); bounds decode time"
    )
    max_resolution: int = Field(518, gt=0, description="largest resolution an upload may ask for (422 above)")

    # --- latent store -----------------------------------------------------------------------
    latent_dtype: Literal["float16", "float32"] = Field("float16", description="dtype of cached latents")
    video_ttl_s: int = Field(24 * 3600, gt=0, description="how long an encoded video stays cached")
    record_keep_s: int = Field(
        7 * 24 * 3600,
        ge=0,
        description="how long a video's record (id, status) outlives its cached latents: an expired video "
        "answers 410 (upload again) for this long, then 404",
    )
    memory_store_bytes: int = Field(2048 * MiB, gt=0, description="embedded store capacity (LRU by bytes)")
    hot_cache_bytes: int = Field(256 * MiB, ge=0, description="in-process LRU of hot frames in front of Redis")
    redis_part_bytes: int = Field(
        4 * MiB - 512,
        gt=1024,
        description="largest Redis hash value; frames above are split (just under a jemalloc size class)",
    )

    # --- encode jobs ------------------------------------------------------------------------
    job_max_attempts: int = Field(3, gt=0, description="deliveries of a job before it ends failed")
    job_claim_idle_ms: int = Field(
        60_000, gt=0, description="a job unacknowledged and without heartbeat this long is claimed by another worker"
    )
    job_heartbeat_ms: int = Field(5_000, gt=0, description="how often a worker refreshes its claim on a running job")
    job_timeout_s: float = Field(
        3600.0,
        ge=0,
        description="longest one attempt's decode and encode may run; past it the attempt fails "
        "(retried within FOURRC_JOB_MAX_ATTEMPTS, then error_code encode_timeout), and a `fourrc worker` whose stuck "
        "thread does not end exits for its supervisor to restart it (0 = no limit)",
    )
    worker_grace_s: float = Field(
        30.0, ge=0, description="seconds a worker's running encode gets to finish on SIGTERM before it is handed back"
    )
    max_encodes_per_tenant: int = Field(
        4, ge=0, description="videos a tenant may have queued or encoding at once (429 above; 0 = no limit)"
    )

    # --- queries ----------------------------------------------------------------------------
    batch_max_size: int = Field(8, gt=0, description="most requests merged into one head call")
    batch_motion_pixels_per_thread: int = Field(
        100_000,
        gt=0,
        description="most output pixels (pairs x H x W) in one motion head call per ONNX Runtime thread, at least one "
        "pair: larger batches and many-pair requests run in chunks.  Past ~1e5 pixels a thread the motion DPT's "
        "full-resolution maps outgrow its caches and a bigger call is slower per pair (default model, 252x196, "
        "7 pairs: 1 thread 1.09-1.13x faster in calls of 2 than in one call; 2 threads, calls of 4, 0.99-1.04x; "
        "bench/pairs.py)",
    )
    batch_max_wait_ms: float = Field(
        0.0,
        ge=0,
        description="how long an idle head waits for companions before it runs a request (requests that arrive "
        "while a call runs are merged into the next one either way); 0: at once, which saves a lone query the "
        "wait and kept the batches and queries/s under load (docs/performance.md)",
    )
    query_queue_max: int = Field(64, gt=0, description="queued head requests before 503 + Retry-After")
    max_track_points: int = Field(4096, gt=0, description="pixels per /tracks request (422 above)")
    max_batch_pairs: int = Field(256, gt=0, description="pairs per POST /query (422 above)")
    query_rate_per_s: float = Field(
        50.0,
        ge=0,
        description="queries per second per tenant, token bucket shared by replicas via Redis "
        "(429 above; 0 = no limit)",
    )
    query_burst: int = Field(100, gt=0, description="queries a tenant may make at once before the rate applies")

    @field_validator("redis_url", "state_redis_url", "api_keys", "api_keys_file", "metrics_tenants", mode="before")
    @classmethod
    def _empty_is_none(cls, v):
        return v or None

    @property
    def uses_redis(self) -> bool:
        return self.redis_url is not None

    @property
    def state_url(self) -> str | None:
        return self.state_redis_url or self.redis_url

    @property
    def runs_embedded_worker(self) -> bool:
        return (not self.uses_redis) if self.embedded_worker is None else self.embedded_worker

    def thread_split(self, cores: int) -> tuple[int, int]:
        """(ONNX Runtime threads, torch threads) of an API process on ``cores`` cores.

        The event loop needs little (a query's Python work is ~3 ms against its head's 10-150 ms),
        so the cores go to the two pools: an encoding process splits them, half (rounded down, at
        least 1) to the heads and the rest to the encoder, because two pools that each take every
        core make a query wait behind the encode's threads; a process that does not encode gives
        the heads every core.  A setting other than 0 is taken as given.
        """
        cores = max(1, cores)
        if self.runs_embedded_worker:
            ort = self.ort_threads or max(1, cores // 2)
            return ort, self.torch_threads or max(1, cores - ort)
        return self.ort_threads or cores, self.torch_threads or cores
