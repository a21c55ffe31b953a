"""Per-tenant limits checked before work is accepted (upload rate, concurrent encodes, query
rate).  The open server has none; :mod:`fourrc.server.auth` installs real ones with API keys."""

from __future__ import annotations


class NoLimits:
    async def before_upload(self, tenant: str) -> None:
        return None

    async def before_query(self, tenant: str) -> None:
        return None
