"""``fourrc view ID``: open a video in the server's browser viewer (``GET /viewer/{id}``).

    fourrc view $ID                 # prints BASE/viewer/ID and opens it in the browser
    fourrc view $ID --no-open       # prints the URL only

The id is checked first (exit 1 with the server's message for an unknown one).  The printed URL
never holds the API key; the browser is given it in the URL fragment (``#key=...``), which a
browser never sends to a server, so the page can authenticate its own requests.  The browser is
Python's ``webbrowser`` choice, so ``$BROWSER`` is honoured.
"""

from __future__ import annotations

import argparse
import sys
from urllib.parse import quote

from .cli_shell import add_connection_arguments, api_errors, connect


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("video_id", metavar="ID")
    parser.add_argument("--no-open", action="store_true", help="print the URL, do not open a browser")
    add_connection_arguments(parser)


def viewer_url(base_url: str, video_id: str, api_key: str | None = None) -> str:
    """``BASE/viewer/ID``, with ``#key=KEY`` when a key is given."""
    url = f"{base_url.rstrip('/')}/viewer/{quote(video_id, safe='')}"
    return url + (f"#key={quote(api_key, safe='')}" if api_key else "")


def run(args: argparse.Namespace) -> int:
    import webbrowser

    with api_errors("view"), connect(args) as client:
        video = client.get_video(args.video_id)
        base, key = str(client.base_url), client.api_key
    print(viewer_url(base, video.id))
    if not args.no_open and not webbrowser.open(viewer_url(base, video.id, key)):
        print("fourrc view: no browser found; open the URL above", file=sys.stderr)
    return 0
