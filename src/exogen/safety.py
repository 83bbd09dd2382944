"""Guards for hostile input: safe names, memory estimates, strict JSON, and the CLIs' one-line errors."""
import argparse
import contextlib
import math
import os
import re
import signal
import stat
import sys
import threading
import warnings
from pathlib import Path

from ._version import __version__
from .errors import UsageError

NAME_RE = re.compile(r"[A-Za-z0-9._-]+")
#: exit status of an interrupted command (128 + SIGINT) and of one whose output pipe closed (128 + SIGPIPE)
EXIT_INTERRUPTED, EXIT_PIPE = 130, 141
#: the largest text file exogen reads (a scenario, a sweep spec, a reference table, a model file) [bytes]
MAX_TEXT_BYTES = 64 * 10**6


def name_problem(name):
    """Why `name` is not a safe file name (letters, digits, -, _, .; not . or ..), or None."""
    if not isinstance(name, str):
        return f"expected a string, got {type(name).__name__} {name!r}"
    if name in ("", ".", "..") or not NAME_RE.fullmatch(name) or len(name) > 200:
        return (f"{name!r} is not a safe file name; allowed: 1 to 200 letters, digits, '-', '_', '.' "
                f"(not '.' or '..')")
    return None


def huge_int(value, key=""):
    """The key path of the first integer in value too large for a float, or None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int):
        try:
            float(value)
        except OverflowError:
            return key or "(value)"
        return None
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    for k, v in items:
        sub = f"{key}[{k}]" if isinstance(k, int) else (f"{key}.{k}" if key else str(k))
        found = huge_int(v, sub)
        if found:
            return found
    return None


def is_path(name) -> bool:
    """Does `name` name a file (an os.PathLike, or a string with a .toml suffix or a path separator) rather
    than a bundled name?"""
    return isinstance(name, os.PathLike) or (isinstance(name, str) and (name.endswith(".toml") or "/" in name
                                                                          or os.sep in name))


def read_named(name_or_path, bundled, what, source, available):
    """(source, text, folder) of a file given by path or by the name of a bundled .toml in the folder
    `bundled` (source: its label's folder, e.g. "scenarios"; available: the bundled names); folder: where
    the files it names are. A one-line ScenarioError for an unknown name or an unreadable file."""
    from .errors import ScenarioError
    s = str(name_or_path)
    if is_path(name_or_path):
        return s, read_text(s, f"{what} file" if what == "scenario" else what), os.path.dirname(os.path.abspath(s))
    res = bundled / f"{s}.toml"
    if not res.is_file():
        raise ScenarioError(f"unknown {what} {s!r}; bundled: {', '.join(available)} "
                            f"(a file needs a .toml suffix or a path separator)")
    return f"{source}/{s}.toml", res.read_text(encoding="utf-8"), str(bundled)


def read_text(path, what):
    """The UTF-8 text of a user's file, or a one-line ScenarioError naming it and what is wrong: it must be
    a regular file (not a FIFO, a device such as /dev/zero, a socket: refused at once, never read) of at most
    MAX_TEXT_BYTES."""
    from .errors import ScenarioError
    p = Path(path)
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except (FileNotFoundError, NotADirectoryError):
        raise ScenarioError(f"{p}: no such {what}") from None
    except IsADirectoryError:
        raise ScenarioError(f"{p}: is a folder, not a {what}") from None
    except (OSError, ValueError) as e:
        raise ScenarioError(f"{p}: cannot read it ({getattr(e, 'strerror', None) or e})") from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise ScenarioError(f"{p}: is a folder, not a {what}")
        if not stat.S_ISREG(info.st_mode):
            raise ScenarioError(f"{p}: not a regular file (a FIFO, device or socket); allowed: a {what} on disk")
        with os.fdopen(os.dup(fd), "rb") as f:
            data = f.read(MAX_TEXT_BYTES + 1)
    except OSError as e:
        raise ScenarioError(f"{p}: cannot read it ({e.strerror or e})") from None
    finally:
        os.close(fd)
    if len(data) > MAX_TEXT_BYTES:
        raise ScenarioError(f"{p}: larger than {size_text(MAX_TEXT_BYTES)}; allowed: a {what} of at most that")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{p}: not UTF-8 text ({e.reason} at byte {e.start})") from None


def available_memory():
    """Bytes of memory available now (MemAvailable, a cgroup limit if lower), or None if unknown."""
    avail = None
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    avail = int(line.split()[1]) * 1024
    except (OSError, ValueError):
        pass
    if avail is None:
        try:
            avail = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
        except (OSError, ValueError, AttributeError):
            return None
    try:
        with open("/sys/fs/cgroup/memory.max", encoding="ascii") as f:
            limit = f.read().strip()
        with open("/sys/fs/cgroup/memory.current", encoding="ascii") as f:
            used = int(f.read().strip())
        if limit != "max":
            avail = min(avail, max(int(limit) - used, 0))
    except (OSError, ValueError):
        pass
    return avail


def size_text(n):
    """Bytes in words: 1.5 GB."""
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if n < 1000 or unit == "PB":
            return f"{n:.3g} {unit}"
        n /= 1000


def check_memory(need, what):
    """UsageError if `need` bytes for `what` do not fit in the available memory."""
    avail = available_memory()
    if avail is not None and need > avail:
        raise UsageError(f"{what} needs about {size_text(need)} of memory; {size_text(avail)} is available")


def finite_or_none(obj):
    """A copy of obj (dicts, lists, numbers) with NaN and infinities as None, numpy scalars as Python's."""
    if isinstance(obj, dict):
        return {k: finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_none(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def strict_json(obj):
    """JSON text that any parser reads: non-finite numbers written as null."""
    import json
    return json.dumps(finite_or_none(obj), indent=2, allow_nan=False) + "\n"


def one_line(message):
    return " ".join(str(message).split("\n")).strip() or "failed"


def fail(message):
    """Print `error: message` on one line; return the bad-input status 2."""
    print(f"error: {one_line(message)}", file=sys.stderr)
    return 2


def cli_name(script, module):
    """How a CLI was called: its console script's name (exogen-run) when sys.argv[0] is that script, else
    `python -m MODULE`."""
    return script if Path(sys.argv[0]).stem == script else f"python -m {module}"


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (`error: ...`, exit 2) and `--version`; script and module (without
    prog) name it as it was called (cli_name)."""

    def __init__(self, *args, script=None, module=None, **kwargs):
        if script is not None and "prog" not in kwargs:
            kwargs["prog"] = cli_name(script, module)
        super().__init__(*args, **kwargs)
        self.add_argument("--version", action="version", version=f"%(prog)s {__version__}",
                          help="print the name and version of exogen and exit")

    def error(self, message):
        print(f"error: {one_line(message)} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(2)


def _terminated(signum, frame):
    raise KeyboardInterrupt


@contextlib.contextmanager
def sigterm_as_interrupt():
    """SIGTERM (Slurm, systemd, docker stop, timeout) raises KeyboardInterrupt, as SIGINT does, while the
    block runs; not where it is ignored, nor outside the main thread (where no handler can be set)."""
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL:
        yield
        return
    signal.signal(signal.SIGTERM, _terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


def warning_line(message, category, filename, lineno, file=None, line=None):
    """A warning as the CLIs print it: `warning: message` on one line of stderr."""
    print(f"warning: {one_line(message)}", file=sys.stderr)


def guard(main, argv):
    """Run a CLI main(argv): Ctrl-C or SIGTERM is one line and exit 130 (unless main handles the
    KeyboardInterrupt); a closed output pipe ends it quietly; a warning is one line (warning_line)."""
    with warnings.catch_warnings():
        warnings.showwarning = warning_line
        try:
            with sigterm_as_interrupt():
                status = main(argv)
            sys.stdout.flush()
            return status
        except KeyboardInterrupt:
            print("error: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        except BrokenPipeError:
            # the reader (e.g. `| head`) is gone: flush nothing more into the closed pipe
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
            return EXIT_PIPE
