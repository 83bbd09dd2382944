"""Checkpoints of a running sweep, and the lock that keeps a second writer away from its result.

While `exogen-sweep` writes DIR/NAME/, it holds an flock'd DIR/.NAME.lock
(a second sweep of the same folder is refused before it starts), and the
finished chunks' rows go to DIR/.NAME.checkpoint/rows-FIRST.json, each
written atomically (a temporary file in that folder, fsync, rename) with the
spec's spec_sha256. A sweep that ends, done or interrupted (SIGINT,
SIGTERM), writes DIR/NAME/ and removes both; one that is killed (SIGKILL,
the out-of-memory killer) leaves the checkpoint, which --resume reads back.

A file holds its rows' numbers as float64 bytes (base64), exact and ~5x
cheaper to write than their decimal text, and the rest as JSON:
{"spec_sha256", "columns", "text": [[sample, status, error or null]],
"numbers": base64 (rows x number columns), "present": base64 (0/1 bytes)}.
"""
import base64
import binascii
import contextlib
import errno
import fcntl
import json
import os
import shutil
import time
from pathlib import Path

import numpy as np

from . import STATUSES, columns, spec_hash
from ..errors import ScenarioError, UsageError
from ..folders import atomic_file

#: the share of a sweep's time its checkpoints may take (measured: a write ~3 ms, mostly fsync)
BUDGET = 0.02
TEXT = ("sample", "status", "error")


class Checkpoint:
    """The checkpoint folder DIR/.NAME.checkpoint of the sweep result DIR/NAME for one spec.

    Writing takes at most `budget` of the time since the checkpoint was made (and one write more):
    a chunk that finishes sooner after the last write waits for the next chunk's. budget=None: every
    chunk is written when it finishes.
    """

    def __init__(self, target, spec, budget=BUDGET):
        target = Path(target)
        self.folder = target.parent / f".{target.name}.checkpoint"
        self.digest = spec_hash(spec)
        self.budget, self.start, self.spent, self.last = budget, time.perf_counter(), 0.0, 0.0
        self.pending = []

    def exists(self):
        return os.path.lexists(self.folder)

    def save(self, rows):
        """A chunk's rows are done: write them (with any waiting), atomically, when the budget allows."""
        self.pending += rows
        now = time.perf_counter()
        if self.budget is None or self.spent + self.last <= self.budget * (now - self.start):
            self.flush()
            self.last = time.perf_counter() - now
            self.spent += self.last

    def flush(self):
        """Write the waiting rows as one file now; UsageError (one line) if the disk refuses."""
        rows = sorted(self.pending, key=lambda r: r["sample"])
        if not rows:
            return
        try:
            self.folder.mkdir(exist_ok=True)
            with atomic_file(self.folder / f"rows-{rows[0]['sample']:09d}.json") as tmp:
                tmp.write_text(encode(rows, self.digest))
            self.pending = []
        except OSError as e:
            raise UsageError(f"{self.folder}: cannot write the checkpoint ({e.strerror or e}); the samples "
                             f"checkpointed before are kept for --resume") from None

    def chunks(self):
        """[(path, rows)] of the checkpointed chunks, from this spec; UsageError or ScenarioError otherwise."""
        if self.folder.is_symlink() or not self.folder.is_dir():
            raise UsageError(f"{self.folder}: not a folder exogen's checkpoints wrote; move it away")
        for part in self.folder.glob(".*.part"):   # a write the kill cut short: never renamed, never counted
            with contextlib.suppress(OSError):
                part.unlink()
        return [(p, decode(p, self.digest)) for p in sorted(self.folder.glob("rows-*.json"))]

    def remove(self):
        shutil.rmtree(self.folder, ignore_errors=True)


def encode(rows, digest):
    """The checkpoint file's text of rows (as the module says)."""
    cols = columns(rows)
    nums = [c for c in cols if c not in TEXT]
    values = np.array([[r.get(c, 0.0) for c in nums] for r in rows], dtype="<f8").reshape(len(rows), len(nums))
    present = np.array([[c in r for c in nums] for r in rows], dtype=np.uint8).reshape(values.shape)
    b64 = lambda a: base64.b64encode(a.tobytes()).decode("ascii")        # noqa: E731
    return json.dumps({"spec_sha256": digest, "columns": cols,
                       "text": [[r["sample"], r["status"], r.get("error")] for r in rows],
                       "numbers": b64(values), "present": b64(present)}) + "\n"


def decode(path, digest):
    """The rows of a checkpoint file, as they were written; UsageError (another spec's) or ScenarioError."""
    damaged = f"{path}: a damaged checkpoint ({{}}); move it away or rerun with --force"
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        if doc["spec_sha256"] != digest:
            raise UsageError(f"--resume: {path} was written from a different spec (its spec_sha256 differs); "
                             f"rerun with --force to start over, or use the spec that wrote it")
        cols, text = doc["columns"], doc["text"]
        nums = [c for c in cols if c not in TEXT]
        values = np.frombuffer(base64.b64decode(doc["numbers"], validate=True), "<f8").reshape(len(text), len(nums))
        present = np.frombuffer(base64.b64decode(doc["present"], validate=True), np.uint8).reshape(values.shape)
        rows = []
        for (sample, status, error), vals, has in zip(text, values.tolist(), present.tolist()):
            if type(sample) is not int or status not in STATUSES or not isinstance(error, (str, type(None))):
                raise ValueError(f"row {sample!r}: sample, status or error of the wrong kind")
            got = {"sample": sample, "status": status, "error": error, **dict(zip(nums, vals))}
            keep = {c for c, h in zip(nums, has) if h} | {"sample", "status"} | ({"error"} if error is not None else set())
            rows.append({c: got[c] for c in cols if c in keep})
        return rows
    except UsageError:
        raise
    except (OSError, UnicodeDecodeError) as e:
        raise ScenarioError(damaged.format(getattr(e, "strerror", None) or e)) from None
    except (ValueError, KeyError, TypeError, binascii.Error) as e:
        raise ScenarioError(damaged.format(e)) from None


class WriterLock:
    """An exclusive flock on DIR/.NAME.lock, held while one sweep writes DIR/NAME; removed on release."""

    def __init__(self):
        self.target = self.path = self.fd = None

    def acquire(self, target):
        """Take the lock of the result folder target, or UsageError (one line) when another sweep holds it."""
        self.target = Path(target)
        self.path = self.target.parent / f".{self.target.name}.lock"
        for _ in range(20):
            fd = self._open()
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as e:
                os.close(fd)
                if e.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                    raise UsageError(f"{self.target}: another exogen sweep is writing it ({self._holder()}); "
                                     f"wait for it to end, or choose another --out or name") from None
                raise UsageError(f"{self.path}: cannot lock it ({e.strerror or e}); choose another --out") from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:                                # else its holder removed it meanwhile: try the new one
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n".encode())
                self.fd = fd
                return self
            os.close(fd)
        raise UsageError(f"{self.path}: the lock file keeps changing; choose another --out")

    def _open(self):
        try:
            return os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC | os.O_NOFOLLOW, 0o666)
        except OSError as e:
            raise UsageError(f"{self.path}: cannot create the sweep's lock file ({e.strerror or e}); "
                             f"choose a writable --out") from None

    def _holder(self):
        with contextlib.suppress(OSError, ValueError):
            return f"pid {int(self.path.read_text().strip())}"
        return "its pid unknown"

    def release(self):
        """Remove the lock file (while still holding it), then let go."""
        if self.fd is None:
            return
        with contextlib.suppress(OSError):
            os.unlink(self.path)
        os.close(self.fd)
        self.fd = None
