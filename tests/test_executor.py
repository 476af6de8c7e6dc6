"""The local executor: results as tasks finish, a worker that dies, the set-up in each worker."""

from __future__ import annotations

import os

import pytest

from autosketch.errors import InputError
from autosketch.executor import Lost, WorkerSetup, make_executor

# The worker's set-up writes this variable; a task reads it back.
SETUP_VARIABLE = "AUTOSKETCH_TEST_SETUP"


def setup_worker(value: str) -> None:
    os.environ[SETUP_VARIABLE] = value


def work(payload: str) -> str:
    """Kills its own worker process for "die"; else the payload and the set-up's value."""
    if payload == "die":
        os._exit(3)
    return f"{payload}:{os.environ.get(SETUP_VARIABLE)}"


def test_a_task_that_kills_its_worker_is_lost_and_the_others_complete():
    payloads = ["a", "die", "b", "c", "d"]
    executor = make_executor("local", jobs=2)
    results = dict(executor.run(work, payloads, WorkerSetup(setup_worker, ("ready",))))
    assert sorted(results) == [0, 1, 2, 3, 4]  # every task once
    assert isinstance(results[1], Lost) and "died" in results[1].message
    assert [results[i] for i in (0, 2, 3, 4)] == ["a:ready", "b:ready", "c:ready", "d:ready"]


def test_bad_executor_settings_are_input_errors():
    for kwargs, message in [
        (dict(name="slurm"), "unknown executor 'slurm'"),
        (dict(jobs=0), "jobs must be a positive integer"),
        (dict(cpus_per_task=True), "cpus_per_task must be"),
        (dict(gpus_per_task=-1.0, name="ray"), "gpus_per_task must be"),
        (dict(gpus_per_task=1.0), "for the ray executor"),
        (dict(address="auto"), "for the ray executor"),
    ]:
        with pytest.raises(InputError, match=message):
            make_executor(**kwargs)


def test_local_threads_share_the_cores_among_the_jobs():
    assert make_executor("local", jobs=1).threads == max(1, os.cpu_count() or 1)
    assert make_executor("local", jobs=64).threads == 1
    assert make_executor("local", jobs=2, cpus_per_task=3).threads == 3
