"""Generations: the names of jobs and of their runs, and the order between them.

A job's generation is ``"t{creation time, ns, TIME_DIGITS digits}x{RANDOM_HEX hex digits}"``;
run ``n`` of job ``g`` writes latents under ``"{g}.{n}"``.  The latent store may live in another
Redis than the job records, so it orders two writers by their names alone: a later run of the
same job, or a run of a later job, is never replaced by an earlier one.

The rules are written here once in Python and once in Lua (:data:`LUA`, built from the same
constants), for the Redis store's scripts that apply them inside Redis; a test runs both on the
same pairs.  Job times are fixed-width digit strings, so they order as strings.
"""

from __future__ import annotations

import re
import secrets
import time

TIME_DIGITS = 19  # nanoseconds since the epoch, zero-padded (enough until the year 2286)
RANDOM_HEX = 12  # 48 random bits: two jobs made in the same nanosecond still differ

_RUN = re.compile(r"(.+)\.([0-9]+)")
_JOB = re.compile(rf"t([0-9]{{{TIME_DIGITS}}})x[0-9a-f]{{{RANDOM_HEX}}}")


def new_job_generation(now_ns: int | None = None) -> str:
    """A new job's generation: unique, and ordered by creation.  The API takes the time from the
    job store (:meth:`JobStore.new_generation`: the state Redis's clock, shared by every
    replica); should that clock step back (a failover to another host) by more than the time
    between a DELETE and the re-upload, the new job only loses a retry (the worker discards what
    the stale job wrote)."""
    now = time.time_ns() if now_ns is None else now_ns
    return f"t{now:0{TIME_DIGITS}d}x{secrets.token_hex(RANDOM_HEX // 2)}"


def run_generation(job: str, run: int) -> str:
    """The latent generation written by run ``run`` of job ``job``."""
    return f"{job}.{run}"


def job_of(generation: str) -> str:
    """The job of latent ``generation`` ``"{job}.{run}"`` (itself when it has no run)."""
    run = _RUN.fullmatch(generation)
    return run[1] if run else generation


def same_job(generation: str, job: str) -> bool:
    """Whether latent ``generation`` belongs to job ``job`` (is it, or one of its runs)."""
    return generation == job or generation.startswith(job + ".")


def later_job(job: str, than: str) -> bool:
    """Whether job ``job`` was created after job ``than``; a name not of the job form is
    earlier than any job."""
    a, b = _JOB.fullmatch(job), _JOB.fullmatch(than)
    return bool(a and (not b or a[1] > b[1]))


def supersedes(current: str, new: str) -> bool:
    """Whether a half-written video of generation ``current`` must not be replaced by the first
    write of generation ``new``: ``current`` is a later run of the same job, or a run of a later
    job.  A stalled run whose job another worker took over, or whose job was deleted and
    uploaded again, must not wipe the newer video, even on its first write."""
    cur, new_ = _RUN.fullmatch(current), _RUN.fullmatch(new)
    if not (cur and new_):
        return False
    if cur[1] == new_[1]:
        return int(cur[2]) > int(new_[2])
    cur_job, new_job = _JOB.fullmatch(cur[1]), _JOB.fullmatch(new_[1])
    return bool(cur_job and new_job and cur_job[1] > new_job[1])


def discardable(owner: str, job: str, or_earlier: bool) -> bool:
    """Whether job ``job``'s cleanup may delete a video whose owner is ``owner`` (the job that
    adopted it, else its generation): it is ``job``'s, or (``or_earlier``, once ``job``'s record
    is gone) it is not a later job's."""
    return same_job(owner, job) or (or_earlier and not later_job(job_of(owner), job))


# The same functions in Lua, for the Redis scripts (prepended to each).  string.match with an
# anchored pattern is Python's fullmatch; '(.+)' is greedy, so the run is after the last dot.
LUA = f"""
local JOB = '^t(' .. string.rep('%d', {TIME_DIGITS}) .. ')x' .. string.rep('[0-9a-f]', {RANDOM_HEX}) .. '$'
local function job_of(g)
  return string.match(g, '^(.+)%.%d+$') or g
end
local function same_job(g, job)
  return g == job or string.sub(g, 1, #job + 1) == job .. '.'
end
local function later_job(job, than)
  local a, b = string.match(job, JOB), string.match(than, JOB)
  return a ~= nil and (b == nil or a > b)
end
local function supersedes(cur, new)
  local cj, cr = string.match(cur, '^(.+)%.(%d+)$')
  local nj, nr = string.match(new, '^(.+)%.(%d+)$')
  if not (cj and nj) then return false end
  if cj == nj then return tonumber(cr) > tonumber(nr) end
  local ct, nt = string.match(cj, JOB), string.match(nj, JOB)
  return ct ~= nil and nt ~= nil and ct > nt
end
local function discardable(owner, job, or_earlier)
  return same_job(owner, job) or (or_earlier and not later_job(job_of(owner), job))
end
"""
