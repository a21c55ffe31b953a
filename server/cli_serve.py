"""``fourrc serve``: the API server.  With no configuration it runs everything in one process
(embedded in-memory store and encode worker); with FOURRC_REDIS_URL it is one of any number of
stateless API replicas in front of Redis and ``fourrc worker`` processes."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from fourrc.server.cli_settings import add_settings_arguments

    parser.add_argument("--log-level", default="info", help="uvicorn log level")
    add_settings_arguments(parser)


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from fourrc.server.app import create_app
    from fourrc.server.cli_settings import settings_from_args

    settings = settings_from_args(args)
    # The app checks its key ring again at startup; checking it here first makes a bad key a
    # one-line CLI error (a KeyConfigError is a ValueError) instead of a traceback from uvicorn's
    # lifespan, and starts nothing.
    from fourrc.server.auth import KeyRing

    KeyRing.from_settings(settings.api_keys, settings.api_keys_file)
    app = create_app(settings)
    # timeout_graceful_shutdown: in-flight requests get this long after SIGTERM; the embedded
    # worker then finishes or hands back its job (Services.stop).
    code = 0
    try:
        uvicorn.run(app, host=settings.host, port=settings.port, log_level=args.log_level, timeout_graceful_shutdown=30)
    except SystemExit as exc:  # uvicorn could not start (port in use, a failed lifespan)
        code = exc.code if isinstance(exc.code, int) else 1
    from fourrc.server import threads

    # a start-up step (a first-start export: ~70 s) or an abandoned decode/encode still runs:
    # neither wait for it nor finalize the interpreter under it
    if threads.alive():
        import logging
        import os

        logging.shutdown()
        os._exit(code)
    return code
