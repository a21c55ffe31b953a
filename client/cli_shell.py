"""What the shell subcommands ``fourrc upload`` / ``status`` / ``query`` / ``export`` / ``view``
share: the connection options, a progress bar, and how an API error becomes an exit status.

The server is ``--url``, else ``$FOURRC_URL``, else ``$FOURRC_BASE_URL`` (the SDK's), else
``http://127.0.0.1:8000``; the API key is ``$FOURRC_API_KEY`` (``--api-key`` overrides it).  An
answer of the server that is an error (404, 409, 422, ...) or an unreachable server prints
``fourrc NAME: <the server's message>`` and exits 1; a failed encode exits 1 with the server's
reason.  Only the SDK is imported (no torch).
"""

from __future__ import annotations

import argparse
import os
import sys
from contextlib import contextmanager

from .errors import APIConnectionError, APIStatusError, VideoFailedError, WaitTimeoutError

ERRORS = (APIStatusError, APIConnectionError, VideoFailedError, WaitTimeoutError)


def add_connection_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--url",
        default=None,
        help="the server (default: $FOURRC_URL, else $FOURRC_BASE_URL, else http://127.0.0.1:8000)",
    )
    parser.add_argument("--api-key", default=None, help="API key (default: $FOURRC_API_KEY)")


def connect(args: argparse.Namespace):
    from ._client import Client

    return Client(args.url or os.environ.get("FOURRC_URL") or None, api_key=args.api_key)


@contextmanager
def api_errors(name: str):
    """Run the body; an API error or an unreachable server ends the command with status 1."""
    try:
        yield
    except ERRORS as exc:
        code = getattr(exc, "code", None)
        text = str(exc)
        print(f"fourrc {name}: {text}" + (f" ({code})" if code and code not in text else ""), file=sys.stderr)
        raise SystemExit(1) from None


class ProgressBar:
    """One line on stderr, redrawn in place on a terminal (else a line per new stage)."""

    def __init__(self, stream=None, width: int = 30):
        self.stream = stream or sys.stderr
        self.width = width
        self.tty = getattr(self.stream, "isatty", lambda: False)()
        self._last: str | None = None

    def show(self, fraction: float, label: str) -> None:
        fraction = min(max(fraction, 0.0), 1.0)
        filled = int(round(fraction * self.width))
        line = f"[{'#' * filled}{'-' * (self.width - filled)}] {fraction:4.0%} {label}"
        if self.tty:
            self.stream.write("\r" + line.ljust(self.width + 30))
        elif label != self._last:
            self.stream.write(line + "\n")
        self._last = label
        self.stream.flush()

    def done(self) -> None:
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()
