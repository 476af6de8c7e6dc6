"""Planning an eval's runs and running them on a pool of worker processes.

One *run* is one (case, set-up) pair: a set-up is an ablation (``ablations.ABLATIONS``)
on the case's ``partial.svg``, or the ``full`` set-up on one of its style variants.
Runs go to an ``executor`` (a local process pool or Ray tasks), each worker with the
executor's torch threads; a run that fails records its error and the others go on.
"""

from __future__ import annotations

from collections.abc import Callable

from autosketch.critic.registry import NO_CRITIC
from autosketch.eval.cases import Case
from autosketch.eval.variants import VARIANT_SETUP
from autosketch.eval.worker import EvalSettings, RunSpec, init_worker, run_one
from autosketch.executor import Executor, Lost, WorkerSetup

ProgressCallback = Callable[[int, int, str, bool], None]


def plan_runs(cases: list[Case], ablations: list[str], variants: bool, settings: EvalSettings) -> list[RunSpec]:
    """Every run, case after case: the ablations, then (with ``variants``) each variant."""
    specs = []
    for case in cases:
        specs += [RunSpec(case, name, None, settings) for name in ablations]
        if variants:
            specs += [RunSpec(case, VARIANT_SETUP, name, settings) for name in case.variants]
    return specs


def execute(
    specs: list[RunSpec], executor: Executor, on_progress: ProgressCallback | None = None, critic: str = NO_CRITIC
) -> list[dict]:
    """Run ``specs`` on ``executor``'s workers; the records come back in ``specs`` order.

    A run whose worker died twice (``executor.Lost``) is recorded as failed.
    """
    records: dict[int, dict] = {}
    setup = WorkerSetup(init_worker, (executor.threads, critic))
    for i, result in executor.run(run_one, specs, setup):
        records[i] = _lost(specs[i], result) if isinstance(result, Lost) else result
        if on_progress is not None:
            on_progress(len(records), len(specs), specs[i].label, bool(records[i].get("ok")))
    return [records[i] for i in range(len(specs))]


def _lost(spec: RunSpec, lost: Lost) -> dict:
    return {
        "case": spec.case.id,
        "setup": spec.setup,
        "variant": spec.variant,
        "run": spec.run_name,
        "ok": False,
        "error": lost.message,
    }
