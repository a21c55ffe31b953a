"""Automatic reference-view selection (DA3 ``model/reference_view_selector.py``), vectorised.

For S >= ``REF_SELECTION_MIN_VIEWS`` views and no pose conditioning, the encoder picks one view
from the cls tokens at the start of block ``alt_start - 1``, moves it to position 0 (the others
keep their relative order), and restores the original order on every exported feature.  The
chosen view receives the "reference" camera token and so defines the world frame.
"""

from __future__ import annotations

from typing import Literal

import torch

RefViewStrategy = Literal["first", "middle", "saddle_balanced", "saddle_sim_range"]
STRATEGIES: tuple[str, ...] = ("first", "middle", "saddle_balanced", "saddle_sim_range")
REF_SELECTION_MIN_VIEWS = 3  # DA3's THRESH_FOR_REF_SELECTION


def select_reference_view(cls_tokens: torch.Tensor, strategy: str = "saddle_balanced") -> torch.Tensor:
    """``cls_tokens (B, S, C) -> (B,)`` long index of the reference view.

    - ``first``: 0; ``middle``: S // 2.
    - ``saddle_balanced`` (DA3 default): the view whose mean cosine similarity to the others, token
      norm and (normalised) token variance, each min-max scaled over the views, are jointly closest
      to 0.5 (L1).
    - ``saddle_sim_range``: the view with the largest range of cosine similarity to the others.
    """
    B, S, _ = cls_tokens.shape
    if strategy not in STRATEGIES:
        raise ValueError(f"unknown reference view strategy {strategy!r}; expected one of {STRATEGIES}")
    if S <= 1 or strategy == "first":
        return torch.zeros(B, dtype=torch.long, device=cls_tokens.device)
    if strategy == "middle":
        return torch.full((B,), S // 2, dtype=torch.long, device=cls_tokens.device)
    feat = cls_tokens / cls_tokens.norm(dim=-1, keepdim=True)
    # The diagonal is 1 for unit vectors; DA3 subtracts it rather than masking, keep that.
    sim = feat @ feat.transpose(1, 2) - torch.eye(S, device=cls_tokens.device, dtype=feat.dtype)
    if strategy == "saddle_sim_range":
        return (sim.max(dim=-1).values - sim.min(dim=-1).values).argmax(dim=1)

    def minmax(m: torch.Tensor) -> torch.Tensor:
        lo, hi = m.min(dim=1, keepdim=True).values, m.max(dim=1, keepdim=True).values
        return (m - lo) / (hi - lo + 1e-8)

    score = (
        (minmax(sim.sum(dim=-1) / (S - 1)) - 0.5).abs()
        + (minmax(cls_tokens.norm(dim=-1)) - 0.5).abs()
        + (minmax(feat.var(dim=-1)) - 0.5).abs()
    )
    return score.argmin(dim=1)


def reorder_index(ref: torch.Tensor, S: int) -> torch.Tensor:
    """``ref (B,) -> order (B, S)``: ``x_reordered = x[b, order[b]]`` puts view ``ref`` first and
    keeps the others in order (e.g. ref 2, S 5 -> [2, 0, 1, 3, 4])."""
    pos = torch.arange(S, device=ref.device).expand(ref.shape[0], S)
    r = ref[:, None]
    order = torch.where((pos > 0) & (pos <= r), pos - 1, pos)
    return torch.where(pos == 0, r, order)


def inverse_index(order: torch.Tensor) -> torch.Tensor:
    """The inverse permutation of ``order (B, S)``: ``x == x_reordered[b, inverse[b]]``."""
    return torch.argsort(order, dim=1)


def gather_views(x: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``x (B, S, ...)`` indexed per batch by ``index (B, S)`` -> (B, S, ...)."""
    b = torch.arange(x.shape[0], device=x.device)[:, None]
    return x[b, index]
