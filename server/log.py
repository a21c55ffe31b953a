"""Structured logs: one JSON object per line, with the video id when a record carries one and the
request id (``X-Request-ID``) of the HTTP request it was logged in."""

from __future__ import annotations

import json
import logging
import sys
import time
from contextvars import ContextVar

# The id of the HTTP request being served (set by ``api.request_id.RequestID``), None elsewhere.
REQUEST_ID: ContextVar[str | None] = ContextVar("fourrc_request_id", default=None)


class JSONFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        doc = {
            "ts": round(record.created, 3),
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": record.getMessage(),
        }
        for key in ("video_id", "tenant", "worker"):
            value = getattr(record, key, None)
            if value is not None:
                doc[key] = value
        request_id = REQUEST_ID.get()
        if request_id is not None:
            doc["request_id"] = request_id
        if record.exc_info:
            doc["exc"] = self.formatException(record.exc_info)
        return json.dumps(doc, default=str)


def configure(level: str = "INFO") -> None:
    """Route the fourrc loggers to stderr as JSON lines (idempotent)."""
    logger = logging.getLogger("fourrc")
    if any(isinstance(h.formatter, JSONFormatter) for h in logger.handlers):
        return
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JSONFormatter())
    logger.addHandler(handler)
    logger.setLevel(level)
    logger.propagate = False
    logging.Formatter.converter = time.gmtime
