"""The official 4RC code as a numerical oracle for tests (never imported: run in its own venv).

``FOURRC_4RC_REFERENCE`` names a folder with the official model code and its harness
(``reference_4rc.py``), ``FOURRC_4RC_REFERENCE_PYTHON`` the interpreter of its virtualenv; ``.ci/run``
sets both.  Without them the tests that need the oracle skip, unless
``FOURRC_4RC_REFERENCE_REQUIRED=1`` (CI), where they fail instead.
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest
from support import ROOT


def oracle() -> tuple[Path, str]:
    """(reference folder, its python), or skip / fail (see the module docstring)."""
    ref, py = os.environ.get("FOURRC_4RC_REFERENCE"), os.environ.get("FOURRC_4RC_REFERENCE_PYTHON")
    if ref and py and (Path(ref) / "reference_4rc.py").is_file():
        return Path(ref), py
    why = "set FOURRC_4RC_REFERENCE (the official 4RC code and reference_4rc.py) and FOURRC_4RC_REFERENCE_PYTHON"
    if os.environ.get("FOURRC_4RC_REFERENCE_REQUIRED") == "1":
        pytest.fail(f"the 4RC oracle is required here: {why} (got {ref!r}, {py!r})")
    pytest.skip(why)


def compare_module():
    """``scripts/compare_4rc.py`` as a module (the comparison the tests and the script share)."""
    spec = importlib.util.spec_from_file_location("compare_4rc", ROOT / "scripts" / "compare_4rc.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
