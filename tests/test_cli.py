"""The `fourrc` command's handling of user mistakes: a clear one-line error and exit status 2,
never a traceback (found in review: each of these printed one)."""

from __future__ import annotations

from pathlib import Path

import pytest

from fourrc.cli import main

SMOKE = Path(__file__).resolve().parents[1] / "configs" / "smoke.yaml"


def _bad_config(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(SMOKE.read_text() + text)
    return path


@pytest.mark.parametrize(
    "argv, says",
    [
        (
            ["eval", "--seeds", "0-100000000000"],
            "evaluation seeds must be in [0, 1000000)",
        ),  # refused before the range is built
        (["eval", "--seeds", "-1"], "evaluation seeds must be in"),
        (["eval", "--seeds", "0", "--checkpoint", "/nonexistent"], "a checkpoint is a directory"),
        (["train", "--config", "/nonexistent.yaml"], "No such file"),
        (["synth", "--seed", "1", "--frames", "0", "--out", "OUT"], "frames"),
        (["synth", "--seed", "1", "--frames", "2", "--fps", "inf", "--out", "OUT"], "--fps must be in"),  # hung
        (["synth", "--seed", "1", "--frames", "2", "--fps", "0.001", "--out", "OUT"], "--fps must be in"),  # traceback
        (
            ["synth", "--seed", "1", "--frames", "2", "--height", "9", "--out", "OUT"],
            "--height must be even",
        ),  # cropped mp4
        (["keys", "new", "acme\n"], None),
        (["eval", "--seeds", "0", "--methods", ""], "no methods"),
        (["eval", "--seeds", "0", "--frames", "1"], "--frames must be >= 2"),
        (["predict", "/nonexistent.mp4", "--out", "OUT"], "/nonexistent.mp4"),
        (["predict", "README.md", "--resolution", "10", "--out", "OUT"], "is below 28"),
        (["predict", "README.md", "--device", "bogus", "--out", "OUT"], "--device 'bogus'"),
        (["eval", "--seeds", "0", "--threads", "-1"], "--threads must be >= 1"),
        (["predict", "README.md", "--resolution", "100000", "--out", "OUT"], "is above 2072"),  # ran out of memory
        (["serve", "--api-keys", "acme:short"], "at least 16 characters"),  # was inside uvicorn's lifespan traceback
        (
            ["eval", "--seeds", "0", "--json", "/nonexistent/dir/x.json"],
            "its folder does not exist",
        ),  # a tenant name with a newline: refused (it broke the keys line)
    ],
)
def test_user_mistakes_are_one_line_errors_with_status_2(argv, says, tmp_path, capsys):
    argv = [str(tmp_path / "out") if a == "OUT" else a for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.strip(), err
    if says:
        assert says in err, err
    assert err.startswith(f"fourrc {argv[0]}: error: "), err  # every subcommand's mistakes look alike


@pytest.mark.parametrize(
    "extra, says",
    [
        ("preset: huge\n", "preset must be one of"),
        ("bogus_key: 1\n", "unknown keys ['bogus_key']"),
        ("log_every: two\n", "expected an integer"),
        ("data: [unclosed\n", "not valid YAML"),
        # found in review: each was accepted and misread, or failed only after a training step
        ("amp: 'off'\n", "amp: expected true or false"),  # a non-empty string is truthy
        ("checkpoint_every: 0\n", "checkpoint_every must be >= 1"),  # ZeroDivisionError after step 1
        ("loss:\n  sparse_fraction: [0.25]\n", "expected a list of 2 numbers"),  # uniform(0.25) is [0.25, 1)
        ("loss:\n  cam_parts: [20, 5]\n", "expected a list of 3 numbers"),  # IndexError in step 1
        ("optim:\n  grad_clip: 0\n", "grad_clip must be > 0"),  # zeroes every gradient
        ("augment:\n  blur_sigma: [0, 1]\n", "blur_sigma must be"),  # a NaN kernel: every step skipped
        ("data:\n  frames: 8\n", "expected a list of 2 numbers"),  # TypeError inside validate
    ],
)
def test_bad_training_configs_are_named(extra, says, tmp_path, capsys):
    assert main(["train", "--config", str(_bad_config(tmp_path, extra)), "--run-dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert says in err and "Traceback" not in err, err


def test_resume_of_a_run_that_does_not_exist_starts_it(tmp_path, capsys):
    """A new machine has no run directory: ``--resume`` starts the run (from ``init_from``)."""
    code = main(
        ["train", "--config", str(SMOKE), "--run-dir", str(tmp_path), "--name", "fresh", "--resume", "--steps", "1"]
    )
    assert code == 0 and "no run in" in capsys.readouterr().out
    assert (tmp_path / "fresh" / "checkpoint.pt").exists() and (tmp_path / "fresh" / "final").is_dir()


def test_no_subcommand_prints_help_and_fails(capsys):
    assert main([]) == 2 and "COMMAND" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
