"""The evaluation metrics of the 4RC paper's experiments (§4), each protocol stated below.

One import for training and evaluation code::

    from fourrc.eval import metrics as M
    r = M.worldtrack_metrics(pred, gt, alignment="sim3", seed=0)     # TrackResult
    r.protocol, r.apd, r.epe, r.fractions, r.alignment

Every result object carries a ``protocol`` string; report it next to every number:

==================================  ==========================================================
protocol                            meaning
==================================  ==========================================================
worldtrack/global-median            WorldTrack APD/EPE, s = median‖gt‖/median‖pred‖ (headline)
worldtrack/per-traj-median          same, one median-norm scale per track
worldtrack/sim3-closed              closed-form Sim(3) (St4RTrack Umeyama/Kabsch) on all points
worldtrack/sim3-ransac(seed=S)      seeded RANSAC Sim(3) (16384 subsample, 1000 x 3-point fits,
                                    inlier < 0.05, refit on inliers)
.../dynamic                         the same on tracks with GT path > 0.01, re-fitted on them
motion/global-median/dynamic        motion head alone: EPE of ΔP̂(τ) = P_q(τ) - P_q(t_q) vs GT on
                                    the dynamic tracks, τ ≠ t_q, the global-median scale of
                                    their positions (zero motion = mean ‖ΔP_gt‖)
tapvid3d/median-depth-adaptive      TAPVid-3D APD (+ 3D-AJ, OA), δ∈{1,2,4,8,16}px @256, strict <
cut3r-evo/sim3-umeyama              ATE / RPE_trans / RPE_rot(deg), evo Sim(3) on camera centres
cut3r/scale, cut3r/scale&shift,     video depth AbsRel / δ<1.25, one alignment per sequence
cut3r/median, cut3r/metric
==================================  ==========================================================

Modules: :mod:`fourrc.eval.align` (Sim3, umeyama, sim3_closed_form, sim3_ransac,
median_norm_scale), :mod:`fourrc.eval.tracking`, :mod:`fourrc.eval.pose`, :mod:`fourrc.eval.depth`.
Only ``scale&shift`` depth alignment imports torch (lazily); everything else is numpy.
"""

from __future__ import annotations

from fourrc.eval.align import RansacSim3, Sim3, median_norm_scale, sim3_closed_form, sim3_ransac, umeyama
from fourrc.eval.depth import ALIGNMENTS as DEPTH_ALIGNMENTS
from fourrc.eval.depth import (
    DepthResult,
    aggregate_depth,
    align_scale_shift_adam,
    align_scale_weiszfeld,
    depth_metrics,
)
from fourrc.eval.depth import resize_to as resize_depth_to
from fourrc.eval.pose import PROTOCOL as POSE_PROTOCOL
from fourrc.eval.pose import (
    PoseResult,
    align_trajectory,
    as_c2w,
    ate,
    c2w_from_w2c,
    pose_metrics,
    pose_metrics_w2c,
    rotation_angle,
    rpe,
)
from fourrc.eval.tracking import (
    TAPVID3D_PIXEL_THRESHOLDS,
    WORLDTRACK_ALIGNMENTS,
    WORLDTRACK_THRESHOLDS,
    MotionResult,
    TapVid3DResult,
    TrackResult,
    mean_over_sequences,
    motion_metrics,
    tapvid3d_metrics,
    worldtrack_all,
    worldtrack_dynamic_mask,
    worldtrack_global_scale,
    worldtrack_gt_in_frame0,
    worldtrack_metrics,
    worldtrack_sample_queries,
    worldtrack_scores,
)

__all__ = [
    "DEPTH_ALIGNMENTS",
    "POSE_PROTOCOL",
    "TAPVID3D_PIXEL_THRESHOLDS",
    "WORLDTRACK_ALIGNMENTS",
    "WORLDTRACK_THRESHOLDS",
    "DepthResult",
    "MotionResult",
    "PoseResult",
    "RansacSim3",
    "Sim3",
    "TapVid3DResult",
    "TrackResult",
    "aggregate_depth",
    "align_scale_shift_adam",
    "align_scale_weiszfeld",
    "align_trajectory",
    "as_c2w",
    "ate",
    "c2w_from_w2c",
    "depth_metrics",
    "mean_over_sequences",
    "median_norm_scale",
    "motion_metrics",
    "pose_metrics",
    "pose_metrics_w2c",
    "resize_depth_to",
    "rotation_angle",
    "rpe",
    "sim3_closed_form",
    "sim3_ransac",
    "tapvid3d_metrics",
    "umeyama",
    "worldtrack_all",
    "worldtrack_dynamic_mask",
    "worldtrack_global_scale",
    "worldtrack_gt_in_frame0",
    "worldtrack_metrics",
    "worldtrack_sample_queries",
    "worldtrack_scores",
]
