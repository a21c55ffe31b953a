"""The content-derived video id: the same bytes, model and pre-processing give the same id.

Fields are typed and length-prefixed before hashing (never plain string concatenation), so no
two different settings can collide by shifting characters between fields.  A tenant salt, when
given, makes ids of different tenants unrelated.
"""

from __future__ import annotations

import hashlib
import json
import struct


def _field(name: str, value: str) -> bytes:
    data = value.encode()
    return struct.pack("<H", len(name)) + name.encode() + struct.pack("<I", len(data)) + data


def video_id(content_sha256: str, model_hash: str, preprocessing: dict, tenant_salt: str = "") -> str:
    h = hashlib.sha256(b"fourrc-video-id/v1")
    h.update(_field("content", content_sha256))
    h.update(_field("model", model_hash))
    h.update(_field("preprocessing", json.dumps(preprocessing, sort_keys=True, separators=(",", ":"))))
    h.update(_field("tenant", tenant_salt))
    return h.hexdigest()[:32]
