"""``fourrc status ID``: a video's status document (``GET /videos/{id}``) as JSON on stdout.

Exit status 0 when the server knows the video (whatever its status), 1 otherwise (404, 410, ...).
"""

from __future__ import annotations

import argparse
import json

from .cli_shell import add_connection_arguments, api_errors, connect


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("video_id", metavar="ID")
    add_connection_arguments(parser)


def run(args: argparse.Namespace) -> int:
    with api_errors("status"), connect(args) as client:
        video = client.get_video(args.video_id)
        print(json.dumps(video.raw, indent=2, sort_keys=True))
    return 0
