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


# -- tenant scoping of the stores ------------------------------------------------------------
# Every store (job records, the job stream, latents, the hot cache) is keyed by a *storage id*:
# the public id itself on an open server, ``<tenant tag>.<public id>`` for a tenant.  A lookup
# is always made in the caller's own namespace, so another tenant's id and an unknown id take
# exactly the same path (a miss) and cannot be told apart by status, body or timing.

PUBLIC_ID_PATTERN = r"^[0-9a-f]{32}$"
_PUBLIC_ID_CHARS = frozenset("0123456789abcdef")


def is_public_id(value: str) -> bool:
    return len(value) == 32 and set(value) <= _PUBLIC_ID_CHARS


def tenant_tag(tenant: str) -> str:
    """A short fixed-size name of the tenant for key names ("" for the open server)."""
    return "" if not tenant else hashlib.sha256(b"fourrc-tenant-tag/v1:" + tenant.encode()).hexdigest()[:16]


def storage_id(public_id: str, tenant: str) -> str:
    tag = tenant_tag(tenant)
    return f"{tag}.{public_id}" if tag else public_id


def public_id(storage_id_: str) -> str:
    return storage_id_.rsplit(".", 1)[-1]
