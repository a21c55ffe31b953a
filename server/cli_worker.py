"""``fourrc worker``: an encode worker on the Redis job stream (run any number, on any host).

SIGTERM/SIGINT stop it gracefully: the job in progress gets FOURRC_WORKER_GRACE_S (default
30 s) to finish, then it is handed back to the stream for another worker.  A job that runs past
FOURRC_JOB_TIMEOUT_S fails its attempt; if its thread (a stuck decoder, a hung device) does not
end, the worker exits with status 3 so that its supervisor starts a fresh process.
"""

from __future__ import annotations

import argparse
import asyncio
import logging
import os
import signal

log = logging.getLogger("fourrc.worker")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from fourrc.server.cli_settings import add_settings_arguments

    parser.add_argument("--name", default=None, help="consumer name in the job stream (default: host-pid)")
    parser.add_argument(
        "--grace",
        type=float,
        default=None,
        help="seconds a running job gets to finish on shutdown (default: FOURRC_WORKER_GRACE_S, 30)",
    )
    add_settings_arguments(
        parser,
        only={
            "redis_url",
            "state_redis_url",
            "key_prefix",
            "checkpoint",
            "device",
            "torch_threads",
            "latent_dtype",
            "video_ttl_s",
            "record_keep_s",
            "redis_part_bytes",
            "job_max_attempts",
            "job_claim_idle_ms",
            "job_heartbeat_ms",
            "max_source_frames",
            "max_duration_s",
            "max_source_pixels",
            "upload_dir",
            "worker_grace_s",
            "job_timeout_s",
        },
    )


async def _main(args: argparse.Namespace) -> int:
    import socket

    from fourrc.server.cli_settings import settings_from_args
    from fourrc.server.log import configure
    from fourrc.server.services import build_stores, build_worker, load_model

    configure()
    settings = settings_from_args(args)
    if not settings.uses_redis:
        log.error("fourrc worker needs FOURRC_REDIS_URL (the embedded server runs its own worker)")
        return 2
    model, info = await asyncio.to_thread(load_model, settings)
    store, jobs, queue = build_stores(settings)
    name = args.name or f"{socket.gethostname()}-{os.getpid()}"
    worker = build_worker(settings, model, info, jobs, queue, store, name=name, exit_when_wedged=True)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, stop.set)
    log.info("worker %s ready: model %s (%s)", name, info.preset, info.hash[:12])
    try:
        await worker.run(stop, grace_s=settings.worker_grace_s if args.grace is None else args.grace)
    finally:
        for c in (store, jobs, queue):
            await c.close()
    if worker.wedged or not stop.is_set():  # run() stopped taking jobs: it was wedged when it returned
        log.error("worker %s exits: a timed-out job's thread does not end", name)
        logging.shutdown()
        os._exit(3)  # the stuck thread would keep the process alive
    log.info("worker %s stopped", name)
    from fourrc.server import threads

    if worker.handed_back or threads.alive():
        # The abandoned encode still runs in its thread; its results are discarded, so do not
        # wait for it nor finalize the interpreter under it.
        logging.shutdown()
        os._exit(0)
    return 0


def run(args: argparse.Namespace) -> int:
    return asyncio.run(_main(args))
