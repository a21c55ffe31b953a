"""The `fourrc` command.

Each subcommand lives with the package it drives (``fourrc.server.cli``, ``fourrc.model.cli``, ...)
and is imported only when it runs, so that ``fourrc --help`` works on a client-only install and a
subcommand never pays for another's imports.  A subcommand module provides::

    def add_arguments(parser: argparse.ArgumentParser) -> None
    def run(args: argparse.Namespace) -> int | None

A mistake in what the user gave (a bad value, a missing or unwritable file, a checkpoint folder that
is not one) raises ``ValueError`` or ``OSError`` from wherever it is found; ``main`` prints it as
``fourrc NAME: error: ...`` and exits 2, without a traceback (``FOURRC_DEBUG=1`` shows it).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

# The user's mistakes, as the subcommands raise them (config validation, pydantic settings and
# CheckpointError are ValueErrors; missing, existing or unwritable paths are OSErrors).
USER_ERRORS = (ValueError, OSError)

# name -> (module, one-line help).  Modules are imported lazily.
COMMANDS: dict[str, tuple[str, str]] = {
    "serve": (
        "fourrc.server.cli_serve",
        "run the API server (embedded store and worker unless FOURRC_REDIS_URL is set)",
    ),
    "upload": ("fourrc.client.cli_upload", "upload a video to a server, print its id (--wait: until it is encoded)"),
    "status": ("fourrc.client.cli_status", "print a video's status (JSON)"),
    "query": ("fourrc.client.cli_query", "write one query's arrays (depth, points, motion, ...) to an .npz"),
    "export": ("fourrc.client.cli_export", "write a video as GLB, PLY, COLMAP, nerfstudio or Rerun (.rrd)"),
    "view": ("fourrc.client.cli_view", "open a video in the server's browser viewer"),
    "worker": ("fourrc.server.cli_worker", "run an encode worker on the Redis job stream"),
    "keys": ("fourrc.server.cli_keys", "make an API key for a tenant (and the hash line the server needs)"),
    "heads": ("fourrc.export.cli", "export the geometry and motion heads to ONNX"),
    "predict": ("fourrc.model.cli_predict", "run the model offline on a video or images and write an .npz"),
    "presets": ("fourrc.model.cli_presets", "list the model presets with their parameter counts"),
    "synth": ("fourrc.synth.cli", "render a synthetic dynamic scene with exact ground truth"),
    "train": ("fourrc.train.cli", "train a model from a config file"),
    "eval": ("fourrc.eval.cli", "evaluate a checkpoint on held-out synthetic scenes"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="fourrc", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (_, help_) in COMMANDS.items():
        sub.add_parser(name, help=help_, add_help=False)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        build_parser().print_help(sys.stderr)
        return 2
    if argv[0] not in COMMANDS:
        build_parser().parse_args(argv)  # --help: exit 0; an unknown command: its error, exit 2
        return 2
    name, rest = argv[0], argv[1:]
    module_name, help_ = COMMANDS[name]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:  # e.g. `fourrc serve` on a client-only install
        if (exc.name or "").split(".")[0] == "fourrc":
            raise  # our own bug, not a missing extra
        print(
            f"fourrc {name}: missing dependency {exc.name!r}; install the full stack with "
            f'`pip install "fourrc[server]"`',
            file=sys.stderr,
        )
        return 2
    parser = argparse.ArgumentParser(prog=f"fourrc {name}", description=help_)
    module.add_arguments(parser)
    args = parser.parse_args(rest)
    try:
        result = module.run(args)
    except USER_ERRORS as exc:
        if os.environ.get("FOURRC_DEBUG"):
            raise
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"fourrc {name}: error: {message}  (FOURRC_DEBUG=1 for the traceback)", file=sys.stderr)
        return 2
    return int(result or 0)


if __name__ == "__main__":
    sys.exit(main())
