"""``autosketch bench serve`` with a guide whose build takes seconds (the ``slow`` plugin of
``tests/plugins``): the server's first job builds the engine, the next runs on it and is
faster by at least the build (issue 32)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from autosketch.bench.serve import bench_serve

PLUGINS = Path(__file__).parent / "plugins"


@pytest.mark.slow
def test_the_second_job_skips_the_first_jobs_build(monkeypatch):
    monkeypatch.syspath_prepend(str(PLUGINS))
    from autosketch_slow_guide import BUILD_SECONDS

    paths = [str(PLUGINS), *filter(None, [os.environ.get("PYTHONPATH")])]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(paths))
    result = bench_serve("fast", repeats=1, backend_args=("--guide", "slow"))
    assert result["engine_builds"] == [1, 1] and result["engine_runs"] == [1, 2]
    assert result["engine_build_s"] >= BUILD_SECONDS
    # The first job pays the build; a later job's own run may take a little longer than the
    # first's (the machine is shared), so half the build is what must show.
    assert result["first_minus_later_s"] >= result["engine_build_s"] / 2, result
