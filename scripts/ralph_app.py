"""Ralph's LRS app for the tests, with one workaround (see scripts/ralph.sh).

ralph-malph 5.1.0's filesystem LRS backend writes every statement to one file
(fs_lrs.jsonl) with the default operation type INDEX, which refuses to write when the
file exists: the second POST /xAPI/statements answers 500 "Statements bulk indexation
failed". The data backend supports APPEND, so the LRS writes append here.
Run: python -m uvicorn ralph_app:app --app-dir scripts
"""

from ralph.backends.data.base import BaseOperationType
from ralph.backends.lrs.fs import FSLRSBackend

_write = FSLRSBackend.write


def _append_write(self, data, target=None, chunk_size=None, ignore_errors=False, operation_type=None):
    return _write(self, data, target, chunk_size, ignore_errors, operation_type or BaseOperationType.APPEND)


FSLRSBackend.write = _append_write

from ralph.api import app  # noqa: E402

__all__ = ["app"]
