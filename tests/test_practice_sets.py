"""The held-out practice sets in tools/ are what their scripts write, and each case is one
the eval can score (a partial, held-out strokes, the full drawing and a prompt)."""

from __future__ import annotations

import filecmp
import json
import subprocess
import sys
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[1] / "tools"
SETS = {
    "make_practice_cases.py": "practice_cases",
    "make_style_practice_cases.py": "practice_cases_styles",
    "make_fresh_practice_cases.py": "practice_cases_fresh",
    "make_fifth_practice_cases.py": "practice_cases_fifth",
    "make_sixth_practice_cases.py": "practice_cases_sixth",
    "make_seventh_practice_cases.py": "practice_cases_seventh",
    "make_eighth_practice_cases.py": "practice_cases_eighth",
    "make_ninth_practice_cases.py": "practice_cases_ninth",
    "make_tenth_practice_cases.py": "practice_cases_tenth",
    "make_eleventh_practice_cases.py": "practice_cases_eleventh",
    "make_twelfth_practice_cases.py": "practice_cases_twelfth",
    "make_thirteenth_practice_cases.py": "practice_cases_thirteenth",
    "make_fourteenth_practice_cases.py": "practice_cases_fourteenth",
    "make_fifteenth_practice_cases.py": "practice_cases_fifteenth",
    "make_sixteenth_practice_cases.py": "practice_cases_sixteenth",
    "make_seventeenth_practice_cases.py": "practice_cases_seventeenth",
    "make_eighteenth_practice_cases.py": "practice_cases_eighteenth",
}


def _differences(compared: filecmp.dircmp) -> list[str]:
    found = [*compared.left_only, *compared.right_only, *compared.diff_files, *compared.funny_files]
    for sub in compared.subdirs.values():
        found += _differences(sub)
    return found


@pytest.mark.parametrize("script, folder", sorted(SETS.items()))
def test_a_practice_set_is_what_its_script_writes(tmp_path, script, folder):
    subprocess.run([sys.executable, str(TOOLS / script), str(tmp_path)], check=True, capture_output=True)
    compared = filecmp.dircmp(tmp_path, TOOLS / folder)
    assert not _differences(compared), f"tools/{folder} differs from what {script} writes"
    for case in sorted(p for p in (TOOLS / folder).iterdir() if p.is_dir()):
        meta = json.loads((case / "meta.json").read_text())
        assert meta["prompt"] and meta["id"] == case.name, case.name
        assert all((case / f"{name}.svg").is_file() for name in ("partial", "heldout", "full")), case.name
