"""``autosketch batch``: complete every row of a manifest, on a local pool or a Ray cluster.

``manifest`` reads the rows (and the files they name, on the driver), ``task`` completes
one row on a worker from the SVG text and options it is sent, ``ledger`` keeps
``results.jsonl`` (what is done, for resuming), ``run`` ties them together.
"""

from __future__ import annotations

from autosketch.batch.run import BatchSummary, run_batch

__all__ = ["BatchSummary", "run_batch"]
