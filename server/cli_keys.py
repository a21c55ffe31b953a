"""``fourrc keys``: make an API key for a tenant, or the hash line of an existing key.

``fourrc keys new TENANT`` prints the new key (give it to the tenant; it is shown once) and, on
the next line, the ``TENANT:sha256:HEX`` line to add to FOURRC_API_KEYS_FILE (or to
FOURRC_API_KEYS, comma-separated).  ``fourrc keys hash TENANT`` reads a key from standard input
and prints its line.  The server never stores a key, only its hash.
"""

from __future__ import annotations

import argparse
import sys


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", required=True)
    new = sub.add_parser("new", help="make a new random key for TENANT")
    new.add_argument("tenant")
    hashed = sub.add_parser("hash", help="the keys-file line of a key read from standard input")
    hashed.add_argument("tenant")


def run(args: argparse.Namespace) -> int:
    from fourrc.server.auth import TENANT_RE, key_line, new_key

    if not TENANT_RE.fullmatch(args.tenant):
        raise ValueError(f"tenant name must match {TENANT_RE.pattern}")
    if args.action == "new":
        key = new_key()
        print(key)
        print(key_line(args.tenant, key))
        return 0
    key = sys.stdin.readline().strip()
    if len(key) < 16:
        raise ValueError("a key has at least 16 characters")
    print(key_line(args.tenant, key))
    return 0
