"""Learning curves of one training run or of several consecutive phases, against wall-clock time.

    python scripts/plot_learning_curves.py RUN_DIR [RUN_DIR ...] --out curves.png [--size 1600x1200] [--smooth 50]

Each RUN_DIR is a ``fourrc train`` run directory (``fourrc.train.loop``):

- ``log.jsonl``: one record per training step (``step``, ``loss``, the loss terms ``depth``,
  ``depth_grad``, ``ray``, ``cam``, ``motion``, ``motion_grad``, ``motion_epe``, ``motion_static_epe``,
  ``correspondence`` (``fourrc.train.loop.TERMS``; NaN when off), ``sec`` = the step's seconds,
  ``clips``);
- ``eval.jsonl`` (optional): one record per held-out evaluation and scene set, ``{"step",
  "clips", "train_hours", "scenes": "standard" | "dynamic", "summary": {method: {metric:
  value}}}``, ``summary`` being ``fourrc.eval.evaluate.evaluate``'s (methods ``model``,
  ``zero_motion``, ``static_scene``).

Several RUN_DIRs are consecutive phases (e.g. the stages of a recipe, each initialised from the
previous one), in the order given.  The x axis is cumulative training wall-clock hours: the sum of
the steps' ``sec`` over the phases so far; an evaluation sits at its phase's start plus its
``train_hours`` (the run's own sum of ``sec``).  Every phase start is a vertical line labelled
with the run directory's name.

Panels: (a) the training losses, each term a running mean over ``--smooth`` steps, log y (symlog,
linear within ±0.01, where a term's mean is <= 0, as confidence-weighted terms such as
``depth_grad`` and ``motion`` are: ``--loss-scale``); (b) held-out motion EPE on the
moving points (``motion_dyn_epe``) of the model against the zero-motion baseline; (c) RPE_t and
RPE_r of the model against the static-scene baseline (the identity camera); (d) depth AbsRel of
the model (and the constant-depth baseline).  (b)-(d) show every scene set in the records
(colour) and need ``eval.jsonl``: without any, the figure has the losses only.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fourrc.train.loop import TERMS

SYMLOG_LINTHRESH = 0.01
LOSS_KEYS = ("loss", *TERMS)  # the training log's terms, as the loop names them
SET_COLOURS = {"standard": "tab:blue", "dynamic": "tab:orange"}
OTHER_COLOURS = ("tab:green", "tab:purple", "tab:brown", "tab:pink")
LOSS_COLOURS = dict(
    zip(
        LOSS_KEYS,
        (
            "black",
            "tab:blue",
            "tab:cyan",
            "tab:green",
            "tab:red",
            "tab:orange",
            "tab:olive",
            "tab:purple",
            "tab:gray",
            "tab:brown",
        ),
        strict=True,
    )
)


@dataclass
class Phase:
    name: str
    start_hours: float  # cumulative wall-clock hours at the phase's first step
    hours: np.ndarray  # (n,) cumulative hours at the end of each logged step
    losses: dict[str, np.ndarray]  # key -> (n,) values (NaN where a record lacks the key)
    evals: list[dict] = field(default_factory=list)  # eval.jsonl records, with "hours" added

    @property
    def end_hours(self) -> float:
        return float(self.hours[-1]) if len(self.hours) else self.start_hours


def read_jsonl(path: Path) -> list[dict]:
    """The records of a JSON-lines file; blank lines and a torn last line (a run killed while
    writing) are skipped."""
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return out


def load_phases(run_dirs: list[Path]) -> list[Phase]:
    phases, offset = [], 0.0
    for d in run_dirs:
        log = d / "log.jsonl"
        if not log.is_file():
            raise FileNotFoundError(f"{log}: no training log")
        recs = read_jsonl(log)
        sec = np.array([float(r.get("sec", 0.0) or 0.0) for r in recs], dtype=np.float64)
        hours = offset + np.cumsum(sec) / 3600.0
        losses = {
            k: np.array([_num(r.get(k)) for r in recs], dtype=np.float64)
            for k in LOSS_KEYS
            if any(k in r for r in recs)
        }
        phase = Phase(d.resolve().name or str(d), offset, hours, losses)
        ev = d / "eval.jsonl"
        if ev.is_file():
            for r in read_jsonl(ev):
                if isinstance(r.get("summary"), dict):
                    phase.evals.append({**r, "hours": offset + float(r.get("train_hours", 0.0))})
        phases.append(phase)
        offset = phase.end_hours
    return phases


def _num(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def running_mean(values: np.ndarray, window: int) -> np.ndarray:
    """Trailing running mean over up to ``window`` finite values (fewer at the start); NaN in,
    NaN out at that step."""
    v = np.asarray(values, dtype=np.float64)
    ok = np.isfinite(v)
    c = np.concatenate([[0.0], np.cumsum(np.where(ok, v, 0.0))])
    n = np.concatenate([[0], np.cumsum(ok)])
    i = np.arange(1, len(v) + 1)
    lo = np.maximum(i - window, 0)
    cnt = n[i] - n[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        out = (c[i] - c[lo]) / cnt
    return np.where(ok & (cnt > 0), out, np.nan)


def eval_series(phases: list[Phase], scenes: str, method: str, metric: str) -> tuple[np.ndarray, np.ndarray]:
    xs, ys = [], []
    for p in phases:
        for r in p.evals:
            if r.get("scenes", "standard") != scenes:
                continue
            v = _num((r["summary"].get(method) or {}).get(metric))
            if math.isfinite(v):
                xs.append(r["hours"])
                ys.append(v)
    order = np.argsort(xs, kind="stable")
    return np.asarray(xs)[order], np.asarray(ys)[order]


def scene_sets(phases: list[Phase]) -> list[str]:
    seen: dict[str, None] = {}
    for p in phases:
        for r in p.evals:
            seen.setdefault(r.get("scenes", "standard"), None)
    return sorted(seen, key=lambda s: (s not in SET_COLOURS, list(SET_COLOURS).index(s) if s in SET_COLOURS else s))


def _colour(name: str, names: list[str]) -> str:
    if name in SET_COLOURS:
        return SET_COLOURS[name]
    others = [n for n in names if n not in SET_COLOURS]
    return OTHER_COLOURS[others.index(name) % len(OTHER_COLOURS)]


def draw_phases(ax, phases: list[Phase], label: bool) -> None:
    for p in phases:
        ax.axvline(p.start_hours, color="0.5", lw=0.8, ls=":", zorder=0)
        if label:
            ax.text(
                p.start_hours,
                1.0,
                f" {p.name}",
                transform=ax.get_xaxis_transform(),
                rotation=90,
                va="top",
                ha="left",
                fontsize=7,
                color="0.35",
                clip_on=True,
            )


def plot_losses(ax, phases: list[Phase], window: int, scale: str = "auto") -> None:
    keys = [k for k in LOSS_KEYS if any(k in p.losses for p in phases)]
    # per phase: no window across a boundary
    curves = {k: [(p.hours, running_mean(p.losses[k], window)) for p in phases if k in p.losses] for k in keys}
    nonpositive = any(np.any(np.isfinite(y) & (y <= 0)) for c in curves.values() for _, y in c)
    for k, c in curves.items():
        for i, (x, y) in enumerate(c):
            ax.plot(x, y, color=LOSS_COLOURS[k], lw=1.6 if k == "loss" else 1.0, label=k if i == 0 else None)
    if scale == "auto":
        scale = "symlog" if nonpositive else "log"
    if scale == "symlog":
        ax.set_yscale("symlog", linthresh=SYMLOG_LINTHRESH)
    else:
        ax.set_yscale("log")  # a log axis leaves values <= 0 out
    note = f", symlog: linear within ±{SYMLOG_LINTHRESH:g}" if scale == "symlog" else ""
    ax.set_ylabel(f"training loss (running mean, {window} steps{note})", fontsize=8)
    ax.set_title("(a) training losses", loc="left", fontsize=10)
    if keys:
        ax.legend(fontsize=7, ncol=4, loc="upper right")


def plot_eval(ax, phases: list[Phase], metric: str, method: str, baseline: str, baseline_label: str, title: str):
    sets = scene_sets(phases)
    for s in sets:
        c = _colour(s, sets)
        x, y = eval_series(phases, s, method, metric)
        if len(x):
            ax.plot(x, y, color=c, marker="o", ms=3, lw=1.3, label=f"model ({s})")
        x, y = eval_series(phases, s, baseline, metric)
        if len(x):
            ax.plot(x, y, color=c, ls="--", lw=1.0, marker="x", ms=3, label=f"{baseline_label} ({s})")
    ax.set_title(title, loc="left", fontsize=10)
    if ax.get_lines():
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, f"no {metric} in eval.jsonl", transform=ax.transAxes, ha="center", va="center", color="0.4")


def parse_size(spec: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in spec.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size {spec!r}: give WIDTHxHEIGHT in pixels, e.g. 1600x1200") from None
    if w < 100 or h < 100:
        raise argparse.ArgumentTypeError("--size: at least 100x100 pixels")
    return w, h


def plot(
    phases: list[Phase], out: Path, size: tuple[int, int], dpi: int = 100, window: int = 50, loss_scale: str = "auto"
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    w, h = size
    # Agg truncates width * dpi to an integer: a quarter pixel more gives exactly (w, h)
    fig = plt.figure(figsize=((w + 0.25) / dpi, (h + 0.25) / dpi), dpi=dpi)
    has_eval = any(p.evals for p in phases)
    if has_eval:
        gs = fig.add_gridspec(3, 2, height_ratios=(1.2, 1, 1))
        ax_loss = fig.add_subplot(gs[0, :])
        ax_mot = fig.add_subplot(gs[1, 0], sharex=ax_loss)
        ax_depth = fig.add_subplot(gs[1, 1], sharex=ax_loss)
        ax_rpet = fig.add_subplot(gs[2, 0], sharex=ax_loss)
        ax_rper = fig.add_subplot(gs[2, 1], sharex=ax_loss)
        plot_eval(
            ax_mot,
            phases,
            "motion_dyn_epe",
            "model",
            "zero_motion",
            "zero motion",
            "(b) held-out motion EPE on moving points (GT m)",
        )
        plot_eval(ax_rpet, phases, "rpe_trans", "model", "static_scene", "identity camera", "(c) held-out RPE_t (GT m)")
        plot_eval(ax_rper, phases, "rpe_rot", "model", "static_scene", "identity camera", "(c) held-out RPE_r (°)")
        plot_eval(ax_depth, phases, "abs_rel", "model", "static_scene", "constant depth", "(d) held-out depth AbsRel")
        evals = (ax_mot, ax_depth, ax_rpet, ax_rper)
        for ax in (ax_rpet, ax_rper):
            ax.set_xlabel("training wall-clock hours (cumulative)")
    else:
        ax_loss = fig.add_subplot(1, 1, 1)
        ax_loss.set_xlabel("training wall-clock hours (cumulative)")
        evals = ()
    plot_losses(ax_loss, phases, window, loss_scale)
    for ax in (ax_loss, *evals):
        draw_phases(ax, phases, label=True)
        ax.grid(alpha=0.3)
    fig.suptitle(" → ".join(p.name for p in phases), fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, format="png")
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run directories, consecutive phases in order")
    ap.add_argument("--out", type=Path, required=True, help="PNG to write")
    ap.add_argument("--size", type=parse_size, default=(1600, 1200), help="WIDTHxHEIGHT in pixels (default 1600x1200)")
    ap.add_argument("--dpi", type=int, default=100, help="dots per inch (default 100)")
    ap.add_argument("--smooth", type=int, default=50, help="running-mean window of the losses, steps (default 50)")
    ap.add_argument(
        "--loss-scale",
        choices=("auto", "log", "symlog"),
        default="auto",
        help="y axis of the losses: log, symlog (shows the terms <= 0), auto: log unless a term is <= 0 (default)",
    )
    args = ap.parse_args(argv)
    if args.smooth < 1 or args.dpi < 10:
        ap.error("--smooth must be >= 1 and --dpi >= 10")
    try:
        phases = load_phases(args.runs)
    except FileNotFoundError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    plot(phases, args.out, args.size, args.dpi, args.smooth, args.loss_scale)
    n_eval = sum(len(p.evals) for p in phases)
    print(
        f"{args.out}: {len(phases)} phase(s), {sum(len(p.hours) for p in phases)} steps, {n_eval} evaluations, "
        f"{phases[-1].end_hours:.2f} h"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
