"""``ReadGate``: a bound on the drawings read in request threads (a job's check, import, render).

Reading and rendering a 2 MB drawing is seconds of CPU and hundreds of MB, like a job; the
gate lets as many run at once as the server has workers and as many wait as its queue holds,
and refuses one more with ``QueueFull`` (429), as the job queue does.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

from autosketch.web.pool import QueueFull


class ReadGate:
    """Up to ``slots`` reads at once and ``queue`` waiting for one to end."""

    def __init__(self, slots: int, queue: int) -> None:
        self.slots = slots
        self.queue = queue
        self._reading = 0
        self._waiting = 0
        self._cond = threading.Condition()

    @contextmanager
    def enter(self) -> Iterator[None]:
        """Hold a slot for the block, waiting for one if the queue has room.

        Raises:
            QueueFull: every slot is taken and ``queue`` requests already wait.
        """
        with self._cond:
            if self._reading >= self.slots and self._waiting >= self.queue:
                raise QueueFull(
                    f"the server is busy: {self._reading} drawings being read and {self._waiting} waiting; "
                    "try again in a few seconds"
                )
            self._waiting += 1
            self._cond.wait_for(lambda: self._reading < self.slots)
            self._waiting -= 1
            self._reading += 1
        try:
            yield
        finally:
            with self._cond:
                self._reading -= 1
                self._cond.notify()
