"""The generation rules run in Python (the memory store, the worker) and in Lua (the Redis
store's scripts): both must answer alike on every pair of names."""

from __future__ import annotations

import itertools

import redis as redis_sync

from fourrc.server.jobs import generation
from fourrc.server.jobs.generation import discardable, job_of, later_job, new_job_generation, same_job, supersedes

# Every pair, every function, in one script call: 1/0 per answer, job_of as a string.
_ALL = (
    generation.LUA
    + """
local out = {}
for i = 1, #ARGV, 2 do
  local a, b = ARGV[i], ARGV[i + 1]
  for _, v in ipairs({supersedes(a, b), later_job(a, b), same_job(a, b), discardable(a, b, false),
                      discardable(a, b, true)}) do
    table.insert(out, v and 1 or 0)
  end
  table.insert(out, job_of(a))
end
return out
"""
)


def _names() -> list[str]:
    early, late = new_job_generation(5 * 10**17), new_job_generation(2 * 10**18)  # fixed width: 0-padded
    odd_time = f"{10**18 + 9:019d}"
    return [
        early,
        late,
        f"{early}.1",
        f"{early}.2",
        f"{early}.10",
        f"{late}.1",
        f"{late}.12.3",  # a dot inside the job part: the run is after the last dot
        "c" * 32,
        "c" * 32 + ".1",
        f"t{odd_time}xABCDEF012345.1",  # upper-case hex: not a job name
        f"t{odd_time}xabc.1",
        f"t{odd_time}x{'a' * 40}",
        "",
    ]


def test_lua_and_python_agree_on_every_pair(redis_url):
    names = _names()
    pairs = list(itertools.product(names, repeat=2))
    client = redis_sync.Redis.from_url(redis_url)
    try:
        answers = client.eval(_ALL, 0, *itertools.chain.from_iterable(pairs))
    finally:
        client.close()
    assert len(pairs) == 169 and len(answers) == 6 * len(pairs)
    for (a, b), lua in zip(pairs, (answers[i : i + 6] for i in range(0, len(answers), 6)), strict=True):
        python = [
            int(supersedes(a, b)),
            int(later_job(a, b)),
            int(same_job(a, b)),
            int(discardable(a, b, False)),
            int(discardable(a, b, True)),
            job_of(a).encode(),
        ]
        assert list(lua) == python, (a, b)


def test_the_order_of_runs_and_jobs():
    early, late = new_job_generation(5 * 10**17), new_job_generation(2 * 10**18)
    assert supersedes(f"{late}.1", f"{early}.7") and not supersedes(f"{early}.7", f"{late}.1")
    assert supersedes(f"{early}.10", f"{early}.9") and not supersedes(f"{early}.1", f"{early}.1")
    assert later_job(late, early) and later_job(early, "c" * 32) and not later_job("c" * 32, early)
    assert generation.run_generation(early, 3) == f"{early}.3" and job_of(f"{early}.3") == early
