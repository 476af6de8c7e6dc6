"""No doodle library the project bundles, is given or fetches yields a drawing held out for
evaluation (``data.excluded_key_ids``: the bench's and acceptance's key_ids)."""

from __future__ import annotations

import gzip
import json
from importlib import resources
from pathlib import Path

import pytest

from autosketch.data import excluded_key_ids, load_category
from autosketch.guide.doodles import BUNDLED, load_library

SHARED_LIST = Path(__file__).resolve().parents[2] / "shared" / "bench" / "excluded-key-ids.txt"


def test_the_bundled_library_holds_no_held_out_drawing():
    data = resources.files("autosketch.guide").joinpath(BUNDLED).read_bytes()
    keys = {json.loads(line)["key_id"] for line in gzip.decompress(data).decode().splitlines() if line.strip()}
    assert excluded_key_ids() and all(key.isdigit() for key in excluded_key_ids())
    assert not keys & excluded_key_ids()
    assert len(keys) == sum(len(v) for v in load_library().values())


@pytest.mark.skipif(not SHARED_LIST.is_file(), reason="needs ../shared/bench/excluded-key-ids.txt beside the checkout")
def test_the_packaged_list_is_the_benchs_list():
    shared = {line.strip() for line in SHARED_LIST.read_text().splitlines() if line.strip() and line[0] != "#"}
    assert excluded_key_ids() == shared


def _line(key: str, word: str = "cat") -> str:
    return json.dumps({"word": word, "key_id": key, "countrycode": "US", "recognized": True,
                       "drawing": [[[0, 10, 20], [0, 5, 0]]]})  # fmt: skip


def test_a_given_or_fetched_library_drops_held_out_drawings(tmp_path, monkeypatch):
    held_out = sorted(excluded_key_ids())[0]
    given = tmp_path / "given.ndjson"
    given.write_text("\n".join([_line("1"), _line(held_out), _line("2")]) + "\n")
    assert [d.key_id for d in load_library(str(given))["cat"]] == ["1", "2"]
    monkeypatch.setenv("AUTOSKETCH_CACHE", str(tmp_path / "cache"))
    folder = tmp_path / "cache" / "quickdraw"
    folder.mkdir(parents=True)
    (folder / "cat.ndjson").write_text(given.read_text())
    assert [d.key_id for d in load_category("cat")] == ["1", "2"]


SHARED_SUBSET = SHARED_LIST.parents[1] / "data" / "quickdraw" / "quickdraw-simplified-344x25.ndjson.gz"


@pytest.mark.skipif(not SHARED_SUBSET.is_file(), reason="needs ../shared/data/quickdraw beside the checkout")
def test_the_bundled_library_is_the_shared_subset_less_the_held_out_drawings():
    """The bundled file is built from ``../shared/data/quickdraw``: the same drawings, in the
    same order, field for field, without any held-out key_id."""
    bundled = resources.files("autosketch.guide").joinpath(BUNDLED).read_bytes()
    ours = [json.loads(line) for line in gzip.decompress(bundled).decode().splitlines() if line.strip()]
    shared = [json.loads(line) for line in gzip.decompress(SHARED_SUBSET.read_bytes()).decode().splitlines() if line]
    assert ours == [d for d in shared if d["key_id"] not in excluded_key_ids()]
