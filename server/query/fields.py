"""Output fields a query may select (``fields=``), and which head each needs."""

from __future__ import annotations

from fourrc.server.errors import Unprocessable

GEOMETRY_FIELDS = ("depth", "depth_conf", "rays", "ray_conf", "extrinsics", "intrinsics", "points")
MOTION_FIELDS = ("motion", "motion_conf", "points_target")
# Not a head's output: the source frame's pixels as the encoder saw them (``store.frame_images``).
IMAGE_FIELDS = ("colors",)
ALL_FIELDS = GEOMETRY_FIELDS + MOTION_FIELDS + IMAGE_FIELDS
ALIASES = {"camera": ("extrinsics", "intrinsics"), "geometry": GEOMETRY_FIELDS, "all": ALL_FIELDS}
DEFAULT_GEOMETRY = ("depth", "depth_conf", "extrinsics", "intrinsics", "points")
DEFAULT_MOTION = ("motion", "motion_conf", "points_target")

FIELDS_DOC = (
    "comma-separated outputs: " + ", ".join(ALL_FIELDS) + "; aliases: camera (extrinsics,intrinsics), "
    "geometry, all. Default: depth,depth_conf,extrinsics,intrinsics,points, plus motion,motion_conf,"
    "points_target when the target differs from the source. colors: the source frame's RGB (H, W, 3) uint8, "
    "the colour of each point of points and points_target"
)


def parse_fields(value: str | list[str] | None, moving: bool) -> tuple[str, ...]:
    """The selected fields, in canonical order; 422 for an unknown name."""
    if value is None or value == "" or value == []:
        return DEFAULT_GEOMETRY + (DEFAULT_MOTION if moving else ())
    names = value.split(",") if isinstance(value, str) else list(value)
    out: set[str] = set()
    for raw in names:
        name = raw.strip()
        if name in ALIASES:
            out.update(ALIASES[name])
        elif name in ALL_FIELDS:
            out.add(name)
        else:
            raise Unprocessable(
                f"unknown field {name!r}; choose from {', '.join(ALL_FIELDS)} or {', '.join(ALIASES)}",
                code="invalid_fields",
            )
    return tuple(f for f in ALL_FIELDS if f in out)


def needs_geometry(fields: tuple[str, ...]) -> bool:
    return any(f in GEOMETRY_FIELDS or f == "points_target" for f in fields)


def needs_motion(fields: tuple[str, ...]) -> bool:
    return any(f in MOTION_FIELDS for f in fields)
