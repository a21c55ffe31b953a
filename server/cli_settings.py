"""Command-line options generated from :class:`~fourrc.server.settings.Settings`, so that
``fourrc serve --help`` lists every setting with its environment variable and default."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import get_args

from fourrc.server.settings import Settings


def _type_of(annotation):
    args = [a for a in get_args(annotation) if a is not type(None)] or [annotation]
    t = args[0]
    if t in (int, float, str):
        return t
    if t is Path:
        return Path
    return str


def add_settings_arguments(parser: argparse.ArgumentParser, only: set[str] | None = None) -> None:
    group = parser.add_argument_group("settings (each also read from its environment variable)")
    for name, field in Settings.model_fields.items():
        if only is not None and name not in only:
            continue
        env = f"FOURRC_{name.upper()}"
        default = field.default
        flag = "--" + name.replace("_", "-")
        help_ = f"{field.description} [env {env}; default {default!r}]"
        if field.annotation in (bool, bool | None):
            group.add_argument(flag, dest=name, default=None, action=argparse.BooleanOptionalAction, help=help_)
        else:
            group.add_argument(flag, dest=name, default=None, type=_type_of(field.annotation), help=help_)


def settings_from_args(args: argparse.Namespace) -> Settings:
    overrides = {k: v for k, v in vars(args).items() if k in Settings.model_fields and v is not None}
    return Settings(**overrides)


def settings_table() -> str:
    """The settings table of docs/configuration.md (markdown)."""
    rows = ["| variable | default | meaning |", "|---|---|---|"]
    for name, field in Settings.model_fields.items():
        default = field.default
        if isinstance(default, Path) and str(default).startswith(str(Path.home())):
            default = "~/" + str(default.relative_to(Path.home()))
        rows.append(f"| `FOURRC_{name.upper()}` | `{default}` | {field.description} |")
    return "\n".join(rows)
