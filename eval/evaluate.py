"""Evaluation of a checkpoint and the baselines on held-out synthetic scenes (``fourrc eval``).

Scenes: ``fourrc.synth.generate_scene(seed, frames, H, W, **options)`` for seeds below
``fourrc.train.config.EVAL_SEED_LIMIT`` (training draws its scenes from seeds >= 1 000 000), at
the processed size of a 4:3 video at the requested long side (e.g. 84 x 112 at 112), so the GT is
exact at the prediction's resolution.  Frames are consecutive at the synth's 12 fps.  The scene
options come from a named held-out set, ``SCENE_SETS`` (``fourrc eval --scenes``; the result's
``settings["scenes"]`` names it, ``"custom"`` for options that are none of them):

- ``standard`` (the default): ``generate_scene``'s defaults ({}), the scenes of the model card's
  evaluation; 12 % of the dense query frame's pixels see moving points (mean over
  seeds 0-19, 8 frames at 84 x 112, the dense-dyn subset);
- ``dynamic``: ``num_objects=6, object_scale=2.0, object_speed=2.0``, six objects twice as large
  moving twice as fast (40 % moving pixels, same measure, 18-77 % per scene), where the motion
  head's share of the error is large enough to measure.  Same seeds protocol.

The model runs as it is served: ``encode`` (reference view chosen by DA3's saddle_balanced rule),
``decode_geometry`` (camera-decoder cameras), ``decode_motion``.  Their world is the reference
view's camera; every point is moved to the *predicted* camera of frame 0 (the paper's world frame
and WorldTrack's, as the server answers: ``fourrc.model.world_frame``) with the predicted frame-0
extrinsics, and the GT to the true camera of frame 0.

Every number comes from ``fourrc.eval.metrics`` under a named protocol:

- **dense tracking** (the paper's Kubric protocol: the middle view as the query, "the 11th" of
  24 frames there; here index T // 2), every pixel, P_q(τ) at all T frames
  vs the GT positions of the same surface points (``Scene.positions_multi``);
  ``worldtrack/sim3-ransac(seed=0)`` (paper Table 1a) and ``worldtrack/global-median``
  (appendix), plus the global-median score on the dynamic tracks only (``.../dynamic``);
- **motion** of the same dense query, the motion head alone (``motion/global-median/dynamic``,
  ``fourrc.eval.tracking.motion_metrics``): the EPE of ΔP̂(τ) = P_q(τ) - P_q(t_q) against the GT
  displacement on the moving points (the dense-dyn subset), all τ ≠ t_q, with the dense-dyn
  global-median scale.  Zero motion scores exactly the mean GT displacement of the moving points,
  the bar a motion head has to clear;
- **sparse tracking** from frame 0 (WorldTrack): ``tracks`` random query pixels of frame 0 (seeded
  by the scene seed), read from P_0(τ) with St4RTrack's query sampling, ``worldtrack/global-median``
  (WorldTrack's headline protocol);
- **video depth**: ``cut3r/scale`` AbsRel and δ<1.25, one scale per sequence, valid pixels
  (GT > 0), valid-pixel-weighted over sequences;
- **camera pose**: ``cut3r-evo/sim3-umeyama`` ATE, RPE_trans, RPE_rot (deg) on the camera
  centres, plain mean over sequences.

Tracking, motion and pose: plain mean over sequences (NaNs, e.g. the dynamic subset of a static
scene, skipped).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from fourrc.eval import metrics as M
from fourrc.model.world_frame import rebase_points, rebase_vectors

from . import baselines

METHODS = ("model", "zero_motion", "static_scene")
# Held-out scene sets: generate_scene options, same seeds protocol (module docstring: ``dynamic`` has
# more, larger and faster objects, ~40 % moving pixels against ~12 %).  The training loop imports it.
SCENE_SETS: dict[str, dict] = {
    "standard": {},
    "dynamic": {"num_objects": 6, "object_scale": 2.0, "object_speed": 2.0},
}
METHOD_LABELS = {
    "model": "fourrc (checkpoint)",
    "zero_motion": "zero motion (model geometry)",
    "static_scene": "static scene (const depth, identity camera, zero motion)",
}
# Column key -> (family, label, higher_is_better).
COLUMNS = {
    "dense_sim3_apd": ("tracking", "Dense APD↑", True),
    "dense_sim3_epe": ("tracking", "Dense EPE↓", False),
    "dense_global_apd": ("tracking", "Dense APD↑", True),
    "dense_global_epe": ("tracking", "Dense EPE↓", False),
    "dense_dyn_apd": ("tracking", "Dyn APD↑", True),
    "dense_dyn_epe": ("tracking", "Dyn EPE↓", False),
    "motion_dyn_epe": ("motion", "Motion EPE↓", False),
    "sparse_global_apd": ("tracking", "Sparse APD↑", True),
    "sparse_global_epe": ("tracking", "Sparse EPE↓", False),
    "sparse_sim3_apd": ("tracking", "Sparse APD↑", True),
    "sparse_sim3_epe": ("tracking", "Sparse EPE↓", False),
    "abs_rel": ("depth", "AbsRel↓", False),
    "delta_1_25": ("depth", "δ<1.25↑", True),
    "ate": ("pose", "ATE↓", False),
    "rpe_trans": ("pose", "RPE_t↓", False),
    "rpe_rot": ("pose", "RPE_r(°)↓", False),
}


@dataclass
class Prediction:
    """One method's outputs on one clip (T frames, H x W), numpy, in the method's own world frame.

    ``depth`` (T, H, W), ``extrinsics`` (T, 3, 4) w2c, ``intrinsics`` (T, 3, 3), ``points``
    (T, H, W, 3) world, ``dense`` (T, H, W, 3) = P_q(τ) for the dense query q = ``query_dense`` at
    every frame's time, ``from_first`` (T, H, W, 3) = P_0(τ)."""

    depth: np.ndarray
    extrinsics: np.ndarray
    intrinsics: np.ndarray
    points: np.ndarray
    dense: np.ndarray
    from_first: np.ndarray
    query_dense: int


@dataclass
class EvalSettings:
    seeds: list[int]
    frames: int = 8
    resolution: int = 112
    tracks: int = 256
    ransac_seed: int = 0
    methods: tuple[str, ...] = METHODS
    scene_options: dict = field(default_factory=dict)  # generate_scene options, e.g. SCENE_SETS["dynamic"]


def scene_set_options(name: str) -> dict:
    """The ``generate_scene`` options of the held-out set ``name`` (``SCENE_SETS``), a copy."""
    if name not in SCENE_SETS:
        raise ValueError(f"unknown scene set {name!r}; one of {', '.join(SCENE_SETS)}")
    return dict(SCENE_SETS[name])


def scene_set_name(options: dict) -> str:
    """The name of the ``SCENE_SETS`` set whose options are ``options``, else ``"custom"``."""
    return next((name for name, opts in SCENE_SETS.items() if opts == dict(options)), "custom")


def eval_size(resolution: int) -> tuple[int, int]:
    """(H, W) of a 4:3 video processed at long side ``resolution``."""
    from fourrc.model.preprocess import processed_size

    return processed_size(480, 640, resolution)


def parse_seeds(spec: str) -> list[int]:
    """ "0-19" / "0,3,7-9" -> sorted unique seeds; refuses training seeds."""
    from fourrc.train.config import EVAL_SEED_LIMIT

    seeds: set[int] = set()
    for part in str(spec).split(","):
        part = part.strip()
        if not part:
            continue
        try:
            lo, hi = (int(v) for v in part.split("-", 1)) if "-" in part.lstrip("-") else (int(part), int(part))
        except ValueError:
            raise ValueError(f"bad seeds {part!r}: give seeds as 0-19 or 0,5,7-9 (non-negative integers)") from None
        if hi < lo:
            raise ValueError(f"bad seed range {part!r}")
        if not (0 <= lo and hi < EVAL_SEED_LIMIT):  # checked before the range is built: 0-10**11 is refused at once
            raise ValueError(
                f"evaluation seeds must be in [0, {EVAL_SEED_LIMIT}) (training uses >= {EVAL_SEED_LIMIT}); got {part!r}"
            )
        seeds.update(range(lo, hi + 1))
    if not seeds:
        raise ValueError("no seeds given")
    return sorted(seeds)


def predict_model(model, scene) -> Prediction:
    """Run the model on a scene's frames as served (see the module docstring)."""
    import torch

    from fourrc.model.preprocess import normalize, spec_for

    T = scene.num_frames
    mid = T // 2
    images = torch.from_numpy(normalize(scene.rgb, spec_for(model.config).normalization))
    latent = model.encode(images, torch.from_numpy(scene.times))
    geo = model.decode_geometry(latent)
    points = geo["points"]
    out = {}
    for name, q in (("dense", mid), ("from_first", 0)):
        if model.has_motion:
            mot = model.decode_motion(latent.select([q] * T), latent, geo["depth_conf"][q : q + 1].expand(T, -1, -1))
            out[name] = (points[q][None] + mot["motion"]).numpy()
        else:
            out[name] = points[q][None].expand(T, -1, -1, -1).numpy()
    return Prediction(
        depth=geo["depth"].numpy(),
        extrinsics=geo["extrinsics"].double().numpy(),
        intrinsics=geo["intrinsics"].double().numpy(),
        points=points.numpy(),
        dense=out["dense"],
        from_first=out["from_first"],
        query_dense=mid,
    )


def to_first_camera(points: np.ndarray, extrinsics: np.ndarray) -> np.ndarray:
    """World points (..., 3) -> the frame of camera 0 of ``extrinsics`` (T, 3, 4) w2c."""
    return rebase_points(np.asarray(points, np.float64), np.asarray(extrinsics[0], np.float64))


def sparse_queries(seed: int, height: int, width: int, n: int) -> np.ndarray:
    """(n, 2) integer (u, v) query pixels of frame 0, seeded by the scene seed."""
    rng = np.random.default_rng([int(seed), 7])
    return np.stack([rng.integers(0, width, n), rng.integers(0, height, n)], axis=1).astype(np.float64)


def scene_ground_truth(scene, tracks: int) -> dict:
    """GT of a scene in the frame of camera 0 (WorldTrack's world)."""
    T = scene.num_frames
    mid = T // 2
    s0 = scene.in_camera_frame(0)
    H, W = scene.height, scene.width
    uv = sparse_queries(scene.meta["seed"], H, W, tracks)
    return {
        "dense": s0.positions_multi(mid, np.arange(T), dtype=np.float64).reshape(T, H * W, 3),
        "sparse": s0.tracks(0, uv, dtype=np.float64),
        "uv": uv,
        "depth": np.where(scene.object_id >= 0, scene.depth, 0.0),
        "extrinsics": scene.extrinsics,
    }


def score(pred: Prediction, gt: dict, ransac_seed: int = 0) -> dict:
    """All metric results (``fourrc.eval.metrics`` result objects) of one method on one scene."""
    T, H, W = pred.depth.shape
    dense = to_first_camera(pred.dense, pred.extrinsics).reshape(T, H * W, 3)
    finite = np.isfinite(gt["dense"]).all(axis=(0, 2))  # pixels that see a surface
    dense, gt_dense = dense[:, finite], gt["dense"][:, finite]
    # ΔP̂(τ) = P_q(τ) - P_q(t_q) moved to camera 0 as a displacement (R_0 ΔP: the positions' rigid
    # change of frame, taken after the difference so that zero motion is exactly 0)
    q = pred.query_dense
    motion = rebase_vectors(np.asarray(pred.dense - pred.dense[q][None], np.float64), pred.extrinsics[0])
    motion = motion.reshape(T, H * W, 3)[:, finite]
    first = to_first_camera(pred.from_first, pred.extrinsics)
    sparse, keep = M.worldtrack_sample_queries(first, gt["uv"], (H, W))
    gt_sparse = gt["sparse"][:, keep]
    if baselines.is_constant_trajectory(pred.extrinsics):
        pose = baselines.pose_metrics_constant(pred.extrinsics, gt["extrinsics"])
    else:
        # Synthetic cameras can move on a straight line, where evo refuses to align (rank 1)
        # although ATE/RPE are well defined: score them (fourrc.eval.align.umeyama).
        pose = M.pose_metrics_w2c(pred.extrinsics, gt["extrinsics"], allow_rank_one=True)
    return {
        "dense_sim3": M.worldtrack_metrics(dense, gt_dense, alignment="sim3", seed=ransac_seed),
        "dense_global": M.worldtrack_metrics(dense, gt_dense, alignment="global"),
        "dense_dyn": M.worldtrack_metrics(dense, gt_dense, alignment="global", subset="dynamic"),
        "motion_dyn": M.motion_metrics(dense, gt_dense, q, pred_motion=motion, subset="dynamic"),
        "sparse_global": M.worldtrack_metrics(sparse, gt_sparse, alignment="global"),
        # the paper's Tab. 1b: sparse tracks "aligned ... using a global Sim(3) transformation via RANSAC"
        "sparse_sim3": M.worldtrack_metrics(sparse, gt_sparse, alignment="sim3", seed=ransac_seed),
        "depth": M.depth_metrics(pred.depth, gt["depth"], alignment="scale"),
        "pose": pose,
    }


def aggregate(per_scene: list[dict]) -> dict:
    """Means over scenes of one method: tracking/motion/pose plain means, depth valid-pixel-weighted."""
    out: dict = {}
    for key in ("dense_sim3", "dense_global", "dense_dyn", "sparse_global", "sparse_sim3"):
        agg = M.mean_over_sequences([s[key] for s in per_scene])
        out[f"{key}_apd"], out[f"{key}_epe"] = agg["apd"], agg["epe"]
        out[f"{key}_protocol"] = agg["protocol"]
    mot = M.mean_over_sequences([s["motion_dyn"] for s in per_scene], keys=("epe",))
    out["motion_dyn_epe"], out["motion_dyn_protocol"] = mot["epe"], mot["protocol"]
    d = M.aggregate_depth([s["depth"] for s in per_scene])
    out["abs_rel"], out["delta_1_25"], out["depth_protocol"] = d["abs_rel"], d["delta_1_25"], d["protocol"]
    p = M.mean_over_sequences([s["pose"] for s in per_scene], keys=("ate", "rpe_trans", "rpe_rot"))
    out.update({k: p[k] for k in ("ate", "rpe_trans", "rpe_rot")})
    out["pose_protocol"] = p["protocol"]
    out["num_scenes"] = len(per_scene)
    return out


def evaluate(model, settings: EvalSettings, progress=None) -> dict:
    """Evaluate ``model`` and the baselines on ``settings.seeds``.  Returns a JSON-able dict with
    ``settings``, ``summary`` (method -> aggregated metrics) and ``scenes`` (per-seed numbers)."""
    from fourrc.synth import generate_scene

    H, W = eval_size(settings.resolution)
    per_method: dict[str, list[dict]] = {m: [] for m in settings.methods}
    scenes = []
    t0 = time.perf_counter()
    for i, seed in enumerate(settings.seeds):
        scene = generate_scene(seed, settings.frames, H, W, **settings.scene_options)
        gt = scene_ground_truth(scene, settings.tracks)
        need_model = any(m in settings.methods for m in ("model", "zero_motion"))
        pm = predict_model(model, scene) if need_model else None
        preds = {
            "model": pm,
            "zero_motion": baselines.zero_motion(pm) if pm is not None else None,
            "static_scene": baselines.static_scene(settings.frames, H, W, settings.frames // 2),
        }
        row = {"seed": seed}
        for m in settings.methods:
            res = score(preds[m], gt, settings.ransac_seed)
            per_method[m].append(res)
            row[m] = {k: v.to_dict() if hasattr(v, "to_dict") else vars(v) for k, v in res.items()}
        scenes.append(row)
        if progress is not None:
            progress(i + 1, len(settings.seeds), time.perf_counter() - t0)
    summary = {m: aggregate(per_method[m]) for m in settings.methods}
    return {
        "settings": {
            "seeds": settings.seeds,
            "frames": settings.frames,
            "resolution": settings.resolution,
            "image_size": [H, W],
            "tracks": settings.tracks,
            "ransac_seed": settings.ransac_seed,
            "dense_query": settings.frames // 2,
            "scenes": scene_set_name(settings.scene_options),
            "scene_options": settings.scene_options,
        },
        "summary": summary,
        "scenes": scenes,
        "seconds": time.perf_counter() - t0,
    }


def _fmt(v: float, key: str) -> str:
    if v is None or not np.isfinite(v):
        return "–"
    if key.endswith("apd") or key == "delta_1_25":
        return f"{100 * v:.2f}"
    return f"{v:.4f}" if abs(v) < 10 else f"{v:.2f}"


def checkpoint_label(checkpoint: dict) -> str:
    """``"PATH (PRESET)"`` of a result's ``checkpoint`` record (``fourrc eval`` writes it), marked
    when untrained."""
    name = checkpoint.get("path") or checkpoint.get("format", "")
    return f"{name} ({checkpoint.get('preset')}{'' if checkpoint.get('trained') else ', UNTRAINED'})"


def markdown_table(result: dict, model_label: str | None = None) -> str:
    """The summary as a markdown table (APD and δ in %, distances in GT metres, RPE_r in degrees).
    The model row names ``model_label``, by default the one of ``result["checkpoint"]``."""
    if model_label is None:
        model_label = checkpoint_label(result["checkpoint"]) if "checkpoint" in result else ""
    summary = result["summary"]
    s = result["settings"]
    keys = list(COLUMNS)
    head1 = [
        "method",
        "Dense sim3",
        "",
        "Dense median",
        "",
        "Dense dyn median",
        "",
        "Motion (moving pts)",
        "Sparse median",
        "",
        "Sparse sim3",
        "",
        "Depth",
        "",
        "Camera",
        "",
        "",
    ]
    head2 = ["", *[COLUMNS[k][1] for k in keys]]
    lines = ["| " + " | ".join(head1) + " |", "|" + "---|" * len(head1), "| " + " | ".join(head2) + " |"]
    for m, agg in summary.items():
        label = METHOD_LABELS.get(m, m)
        if m == "model" and model_label:
            label = f"{label}: {model_label}"
        cells = []
        for k in keys:
            same = m == "zero_motion" and COLUMNS[k][0] in ("depth", "pose") and "model" in summary
            cells.append("= model" if same else _fmt(agg.get(k), k))  # an older result may lack a key: –
        lines.append("| " + " | ".join([label, *cells]) + " |")
    any_m = next(iter(summary.values()))
    options = s.get("scene_options") or {}
    scenes = s.get("scenes") or scene_set_name(options)  # results written before the sets: by options
    opts = f" ({', '.join(f'{k}={v}' for k, v in options.items())})" if options else ""
    motion_protocol = any_m.get("motion_dyn_protocol", "motion/global-median/dynamic")
    notes = [
        "",
        f"{len(s['seeds'])} held-out synthetic scenes of the `{scenes}` set{opts} (seeds "
        f"{s['seeds'][0]}..{s['seeds'][-1]}), {s['frames']} frames at "
        f"{s['image_size'][0]}x{s['image_size'][1]} (12 fps), dense query = frame {s['dense_query']}, "
        f"{s['tracks']} sparse tracks from frame 0.",
        f"Protocols: Dense sim3 = `{any_m['dense_sim3_protocol']}` (paper Tab. 1a); Dense median = "
        f"`{any_m['dense_global_protocol']}`; Dense dyn = `{any_m['dense_dyn_protocol']}` (moving points only); "
        f"Motion = `{motion_protocol}` (the motion head alone: P_q(τ) - P_q(t_q) vs the GT displacement on "
        "the moving points, τ ≠ t_q, with the Dense dyn scale; both zero-motion baselines score the mean GT "
        "displacement); "
        f"Sparse median = `{any_m['sparse_global_protocol']}` (WorldTrack headline); Sparse sim3 = "
        f"`{any_m['sparse_sim3_protocol']}` (paper Tab. 1b); depth `{any_m['depth_protocol']}` "
        f"(valid-pixel-weighted); camera `{any_m['pose_protocol']}` (plain mean).  APD and δ in %, EPE/ATE/RPE_t in "
        "GT metres, RPE_r in degrees.",
        '"= model": the zero-motion baseline reuses the checkpoint\'s depth and cameras.  The identity camera '
        "has no Sim(3) alignment (one centre); it is scored with its best one (all centres on the GT centroid).",
    ]
    return "\n".join(lines + notes)
