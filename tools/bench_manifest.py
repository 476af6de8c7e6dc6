"""Write a batch manifest of the bench cases: ``python tools/bench_manifest.py CASES_DIR OUT.jsonl [KEY=VALUE ...]``.

Each KEY=VALUE is an option of every row, its value read as JSON when it parses
(``preset=fast iterations=5 seed=0``). Example::

    python tools/bench_manifest.py ../shared/bench/cases bench.jsonl preset=fast
    autosketch batch bench.jsonl --out batch-out --jobs 2
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from autosketch.batch.cases import case_rows, manifest_text


def _value(text: str):
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def main(argv: list[str]) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[2:]):
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    options = {k: _value(v) for k, v in (a.split("=", 1) for a in argv[2:])}
    rows = case_rows(argv[0], options)
    Path(argv[1]).write_text(manifest_text(rows), encoding="utf-8")
    print(f"wrote {len(rows)} rows to {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
