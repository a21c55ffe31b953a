"""API keys: who is calling (the tenant), from ``Authorization: Bearer KEY``.

Keys are random 32-byte secrets (``fourrc keys new TENANT`` makes one); only their SHA-256 is
kept, in FOURRC_API_KEYS (``TENANT:sha256:HEX``, or ``TENANT:KEY`` which is hashed at start) or in
FOURRC_API_KEYS_FILE (one ``TENANT:sha256:HEX`` per line, ``#`` comments).  A presented key is
hashed and compared against every stored hash with :func:`hmac.compare_digest`, without an early
exit, so the time taken does not depend on which key (if any) matched.
"""

from __future__ import annotations

import hashlib
import hmac
import re
import secrets
from dataclasses import dataclass
from pathlib import Path

from fastapi import Request

from fourrc.server.errors import Unauthorized

TENANT_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.@-]{0,63}$")
HASH_RE = re.compile(r"^[0-9a-f]{64}$")
KEY_PREFIX = "4rc_"


class KeyConfigError(ValueError):
    """FOURRC_API_KEYS / FOURRC_API_KEYS_FILE is malformed (the server refuses to start)."""


def hash_key(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def new_key() -> str:
    return KEY_PREFIX + secrets.token_urlsafe(32)


def key_line(tenant: str, key: str) -> str:
    """The line an operator adds to the keys file for ``key``."""
    return f"{tenant}:sha256:{hash_key(key)}"


@dataclass(frozen=True)
class _Entry:
    digest: bytes
    tenant: str


def parse_entry(text: str, where: str) -> _Entry:
    tenant, sep, secret = text.strip().partition(":")
    if not sep or not secret:
        raise KeyConfigError(f"{where}: expected TENANT:KEY or TENANT:sha256:HEX")
    if not TENANT_RE.fullmatch(tenant):  # fullmatch: "$" alone lets a trailing newline through
        raise KeyConfigError(f"{where}: tenant name {tenant!r} must match {TENANT_RE.pattern}")
    if secret.startswith("sha256:"):
        digest = secret[len("sha256:") :].lower()
        if not HASH_RE.match(digest):
            raise KeyConfigError(f"{where}: sha256 hash must be 64 hex digits")
    else:
        if len(secret) < 16:
            raise KeyConfigError(f"{where}: a plain key must have at least 16 characters")
        digest = hash_key(secret)
    return _Entry(bytes.fromhex(digest), tenant)


class KeyRing:
    """The configured key hashes and their tenants."""

    def __init__(self, entries: list[_Entry]):
        if not entries:
            raise KeyConfigError("no API keys configured")
        self._entries = tuple(entries)
        if len({e.digest for e in entries}) != len(entries):
            raise KeyConfigError("the same key is configured twice")

    @classmethod
    def from_settings(cls, api_keys: str | None, api_keys_file: Path | None) -> KeyRing | None:
        entries: list[_Entry] = []
        for k, item in enumerate((api_keys or "").split(",")):
            if item.strip():
                entries.append(parse_entry(item, f"FOURRC_API_KEYS entry {k + 1}"))
        if api_keys_file is not None:
            try:
                text = Path(api_keys_file).read_text()
            except OSError as exc:
                raise KeyConfigError(f"FOURRC_API_KEYS_FILE: {exc}") from exc
            for n, line in enumerate(text.splitlines(), 1):
                line = line.split("#", 1)[0].strip()
                if line:
                    entries.append(parse_entry(line, f"{api_keys_file}:{n}"))
            if not entries:
                raise KeyConfigError(f"FOURRC_API_KEYS_FILE {api_keys_file} has no keys")
        return cls(entries) if entries else None

    @property
    def tenants(self) -> set[str]:
        return {e.tenant for e in self._entries}

    def tenant_for(self, key: str) -> str | None:
        digest = hashlib.sha256(key.encode()).digest()
        found: str | None = None
        for entry in self._entries:  # every entry, no early exit
            if hmac.compare_digest(entry.digest, digest):
                found = entry.tenant
        return found


class ApiKeyAuth:
    """``services.auth``: the tenant of a request, or 401."""

    def __init__(self, keys: KeyRing):
        self.keys = keys

    async def tenant_of(self, request: Request) -> str:
        header = request.headers.get("authorization", "")
        scheme, _, key = header.partition(" ")
        if scheme.lower() != "bearer" or not key.strip():
            raise Unauthorized("missing API key: send `Authorization: Bearer KEY`")
        tenant = self.keys.tenant_for(key.strip())
        if tenant is None:
            raise Unauthorized("invalid API key")
        return tenant
