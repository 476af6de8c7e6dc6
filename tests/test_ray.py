"""The Ray executor on a local Ray of 2 CPUs: batch and eval give what the local pool gives."""

from __future__ import annotations

import json
import os

import pytest

from autosketch.batch import run_batch
from autosketch.batch.cases import case_rows, manifest_text
from autosketch.batch.ledger import RESULTS_NAME
from autosketch.eval.harness import run_eval
from bench_cases import FIXTURE_CASES, SHARED_CASES

pytestmark = pytest.mark.slow
# Few steps and cases: these tests check that Ray runs the same work, not its quality.
QUICK = {"preset": "fast", "iterations": 5}
CASES = 4


@pytest.fixture(scope="module")
def ray_cluster():
    """A local Ray of 2 CPUs, as a cluster the executor finds started (and leaves running)."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level="ERROR")
    yield ray
    ray.shutdown()


def _lines(out) -> dict[str, dict]:
    return {r["id"]: r for r in map(json.loads, (out / RESULTS_NAME).read_text().splitlines())}


def test_a_batch_on_ray_writes_the_svgs_the_local_pool_writes(ray_cluster, tmp_path):
    cases = SHARED_CASES if SHARED_CASES.is_dir() else FIXTURE_CASES
    rows = case_rows(cases, QUICK)[:CASES]
    manifest = tmp_path / "bench.jsonl"
    manifest.write_text(manifest_text(rows))
    local = run_batch(manifest, tmp_path / "local", jobs=2)
    on_ray = run_batch(manifest, tmp_path / "ray", executor="ray", jobs=2)
    assert local.ok == on_ray.ok == len(rows) and not on_ray.failed
    for row in rows:
        name = f"{row['id']}.svg"
        assert (tmp_path / "ray" / name).read_bytes() == (tmp_path / "local" / name).read_bytes()
    assert {k: v["scores"] for k, v in _lines(tmp_path / "ray").items()} == {
        k: v["scores"] for k, v in _lines(tmp_path / "local").items()
    }
    assert ray_cluster.is_initialized()  # a Ray the caller started is left running

    again = run_batch(manifest, tmp_path / "ray", executor="ray")
    assert again.skipped == len(rows) and again.ok == 0


def test_eval_on_ray_gives_the_local_pools_numbers(ray_cluster, tmp_path):
    quick = dict(preset="fast", iterations=6, strokes=8, critic="none")
    local = run_eval(FIXTURE_CASES, tmp_path / "local", ["full"], jobs=2, **quick)
    on_ray = run_eval(FIXTURE_CASES, tmp_path / "ray", ["full"], jobs=2, executor="ray", **quick)
    assert on_ray["settings"]["executor"] == "ray"
    assert [r["ok"] for r in on_ray["runs"]] == [True, True]
    assert [r["scores"] for r in on_ray["runs"]] == [r["scores"] for r in local["runs"]]
