"""What a solver library written in C or C++ prints while it runs, caught from the process's
standard output and error (file descriptors 1 and 2), for solvers whose log is their only
report of incumbents over time (OR-Tools' SCIP and CBC have no callback from Python)."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
import tempfile
from collections.abc import Iterator


def _flush_all() -> None:
    """Flush Python's streams and the C library's (a solver's buffered ``printf`` output)."""
    sys.stdout.flush()
    sys.stderr.flush()
    ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def captured_output() -> Iterator[list[str]]:
    """Send file descriptors 1 and 2 to a temporary file while the block runs; the yielded
    list holds the text written there once the block ends."""
    found: list[str] = []
    _flush_all()
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile() as log:
        try:
            os.dup2(log.fileno(), 1)
            os.dup2(log.fileno(), 2)
            yield found
        finally:
            _flush_all()
            for fd, copy in zip((1, 2), saved, strict=True):
                os.dup2(copy, fd)
                os.close(copy)
            log.seek(0)
            found.append(log.read().decode(errors="replace"))
