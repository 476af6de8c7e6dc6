"""The docs describe today's code: the names a user types are the ones the code takes.

Every guide and fit loss the CLI accepts has a row in ``docs/backends.md``; every flag of the
options model is in ``docs/cli.md`` and serve's in ``docs/web.md``; the modules and files
``docs/how-it-works.md`` names exist; the README stays a manual of at most 200 lines; the
generated tables of ``docs/benchmarks.md`` and the README are what the saved results give.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from autosketch.guide.config import GUIDE_CONFIGS
from autosketch.guide.plugins import PLUGIN_GROUP
from autosketch.optimize.fit_losses import LOSS_CONFIGS
from autosketch.pipeline.options import BACKEND, BACKEND_OPTION, OPTIONS, options_of

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
SRC = ROOT / "src" / "autosketch"
# The README is the user's manual; the lab notebook is docs/.
MAX_README_LINES = 200


def table_names(text: str) -> set[str]:
    """The backticked names that begin a markdown table row ("| `doodle` | ...")."""
    return set(re.findall(r"^\| `([\w:.-]+)`", text, flags=re.M))


def test_every_guide_and_loss_the_cli_accepts_has_a_row_in_backends_md():
    rows = table_names((DOCS / "backends.md").read_text())
    missing = sorted((set(GUIDE_CONFIGS) | set(LOSS_CONFIGS)) - rows)
    assert not missing, f"docs/backends.md has no row for {missing}"


def test_every_completion_flag_is_in_cli_md_and_serves_in_web_md():
    cli, web = (DOCS / "cli.md").read_text(), (DOCS / "web.md").read_text()
    flags = [o.negative or o.cli_flag for o in OPTIONS if o.type is not bool or o.negative or o.default is False]
    assert not [f for f in flags if f not in cli], "flags missing from docs/cli.md"
    serve = [o.cli_flag for o in options_of(BACKEND, BACKEND_OPTION)]
    assert not [f for f in serve if f not in web], "serve's backend flags missing from docs/web.md"


def test_the_modules_and_files_how_it_works_names_exist():
    text = (DOCS / "how-it-works.md").read_text()
    modules = set(re.findall(r"`autosketch\.([\w.]+)`", text)) - {PLUGIN_GROUP.split(".", 1)[1]}
    missing = [m for m in modules if not (SRC.joinpath(*m.split(".")).with_suffix(".py").is_file()
                                          or SRC.joinpath(*m.split(".")).is_dir())]  # fmt: skip
    files = set(re.findall(r"`((?:[\w]+/)+[\w]+\.(?:py|toml))`", text))
    missing += [f for f in files if not (SRC / f).is_file()]
    assert not missing, f"docs/how-it-works.md names what does not exist: {sorted(missing)}"


def test_the_readme_is_a_manual_of_at_most_200_lines():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= MAX_README_LINES, f"README.md has {len(lines)} lines"


def test_the_generated_tables_are_what_the_saved_results_give():
    check = subprocess.run([sys.executable, str(ROOT / "tools" / "benchmarks_doc.py"), "--check"],
                           capture_output=True, text=True)  # fmt: skip
    assert check.returncode == 0, check.stdout + check.stderr
