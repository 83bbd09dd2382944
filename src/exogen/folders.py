"""Result folders that exogen owns: checked before a run, written atomically, replaced only when exogen's.

Each result folder carries MANIFEST (what wrote it); --force replaces only
such folders. A folder is written as a hidden temporary sibling
`.NAME.tmp-*` (with a PID_FILE naming its process) and renamed into place
without replacing anything; later runs remove the temporaries of dead
processes of the same NAME, and nothing else.
"""
import contextlib
import ctypes
import errno
import json
import os
import shutil
import socket
import tempfile
from pathlib import Path

from ._version import __version__
from .errors import UsageError
from .safety import name_problem

MANIFEST = ".exogen-result.json"
PID_FILE = ".exogen-pid.json"


def _start_time(pid):
    """The process's start time in clock ticks since boot (Linux), or None."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as f:
            return int(f.read().rsplit(")", 1)[1].split()[19])
    except (OSError, ValueError, IndexError):
        return None


def _owner():
    return {"pid": os.getpid(), "start": _start_time(os.getpid()), "host": socket.gethostname()}


def _alive(owner):
    try:
        os.kill(int(owner["pid"]), 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, ValueError, TypeError):
        return True
    return owner.get("start") is None or _start_time(owner["pid"]) in (None, owner["start"])


def _read_json(path):
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def clean_stale(parent, name):
    """Remove `.NAME.tmp-*` and `.NAME.old-*` folders left by dead exogen processes of this host."""
    parent = Path(parent)
    try:
        candidates = list(parent.glob(f".{name}.tmp-*")) + list(parent.glob(f".{name}.old-*"))
    except OSError:
        return
    for d in candidates:
        owner = _read_json(d / PID_FILE) if d.is_dir() and not d.is_symlink() else None
        if not isinstance(owner, dict) or owner.get("name") != name or owner.get("host") != socket.gethostname():
            continue
        if _alive(owner):
            continue
        kept = d / name
        if d.name.startswith(f".{name}.old-") and kept.is_dir() and not (parent / name).exists():
            with contextlib.suppress(OSError):
                os.rename(kept, parent / name)          # a killed --force: put the old result back
        shutil.rmtree(d, ignore_errors=True)


def owned(directory, kind):
    """Did exogen write `directory` as a result of this kind (run, sweep)? The manifest says."""
    d = Path(directory)
    if d.is_symlink() or not d.is_dir():
        return False
    m = _read_json(d / MANIFEST)
    return isinstance(m, dict) and m.get("written_by") == "exogen" and m.get("kind") == kind


def _probe(parent, flag):
    try:
        parent.mkdir(parents=True, exist_ok=True)
        os.rmdir(tempfile.mkdtemp(dir=parent, prefix=".exogen-probe-"))
    except OSError as e:
        what = "is not a folder" if isinstance(e, (FileExistsError, NotADirectoryError)) else \
            f"cannot write there ({e.strerror or e})"
        raise UsageError(f"{flag} {parent}: {what}; choose a writable folder") from None


def check_target(directory, kind, force=False, flag="--out", keep=False):
    """Before any work: the name is safe, the parent writable, and an existing result replaceable.

    keep=True (resume): the folder may exist, and must be exogen's.
    """
    directory = Path(directory)
    problem = name_problem(directory.name)
    if problem:
        raise UsageError(f"name: {problem}")
    _probe(directory.parent, flag)
    clean_stale(directory.parent, directory.name)
    if not os.path.lexists(directory):
        return
    if not owned(directory, kind):
        raise UsageError(f"{directory} exists and was not written by exogen {kind} (no {MANIFEST}); "
                         f"refusing to replace it: move it away or choose another {flag}")
    if not (force or keep):
        raise UsageError(f"{directory} exists; pass --force to replace it")


def _renameat2():
    try:
        f = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return None
    f.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    return f


def rename_noreplace(src, dst):
    """Rename src to dst; FileExistsError if dst exists (atomically where renameat2 works)."""
    f = _renameat2()
    if f is not None:
        at_fdcwd, noreplace = -100, 1
        if f(at_fdcwd, os.fsencode(src), at_fdcwd, os.fsencode(dst), noreplace) == 0:
            return
        err = ctypes.get_errno()
        if err == errno.EEXIST:
            raise FileExistsError(err, os.strerror(err), str(dst))
        if err not in (errno.EINVAL, errno.ENOSYS, errno.EPERM, errno.ENOTSUP):
            raise OSError(err, os.strerror(err), str(dst))
    if os.path.lexists(dst):
        raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), str(dst))
    try:
        os.rename(src, dst)
    except OSError as e:
        if e.errno in (errno.EEXIST, errno.ENOTEMPTY, errno.ENOTDIR, errno.EISDIR):
            raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), str(dst)) from None
        raise


def _sibling(directory, kind):
    """A new hidden sibling folder `.NAME.KIND-*` marked with this process."""
    d = Path(tempfile.mkdtemp(dir=directory.parent, prefix=f".{directory.name}.{kind}-"))
    (d / PID_FILE).write_text(json.dumps({**_owner(), "name": directory.name}))
    return d


def _replace(tmp, directory, kind):
    """Put tmp in place of directory, an exogen result of this kind; the old one goes only once tmp is in."""
    if not owned(directory, kind):
        raise UsageError(f"{directory} was not written by exogen {kind} (no {MANIFEST}); refusing to replace it")
    holder = _sibling(directory, "old")
    try:
        os.rename(directory, holder / directory.name)
    except FileNotFoundError:
        pass                                            # gone meanwhile: nothing to keep aside
    try:
        rename_noreplace(tmp, directory)
    except BaseException:
        with contextlib.suppress(OSError):
            rename_noreplace(holder / directory.name, directory)
        if not (holder / directory.name).exists():       # else keep it: a later run puts it back
            shutil.rmtree(holder, ignore_errors=True)
        raise
    shutil.rmtree(holder, ignore_errors=True)


@contextlib.contextmanager
def atomic_dir(directory, force=False, kind="run", info=None):
    """Yield a temporary sibling folder; on success it becomes `directory` whole, with MANIFEST.

    An existing directory is never replaced unless force=True and exogen
    wrote it (its MANIFEST, of this kind). On any error the temporary folder
    is removed and nothing changes; OSErrors (a full disk) become one-line
    UsageErrors.
    """
    directory = Path(directory)
    check_target(directory, kind, force)
    try:
        tmp = _sibling(directory, "tmp")
    except OSError as e:
        raise UsageError(f"{directory.parent}: cannot write there ({e.strerror or e})") from None
    try:
        os.chmod(tmp, 0o755)
        yield tmp
        manifest = {"written_by": "exogen", "version": __version__, "kind": kind, "name": directory.name,
                    **(info or {})}
        (tmp / MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
        if os.path.lexists(directory) and force:
            _replace(tmp, directory, kind)
        else:
            _place(tmp, directory)
        with contextlib.suppress(OSError):
            (directory / PID_FILE).unlink()
    except OSError as e:
        shutil.rmtree(tmp, ignore_errors=True)
        raise UsageError(f"{directory}: cannot write the results ({e.strerror or e}); nothing written") from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _place(tmp, directory):
    try:
        rename_noreplace(tmp, directory)
    except FileExistsError:
        raise UsageError(f"{directory} appeared while this ran; kept it (pass --force to replace an exogen "
                         f"result)") from None


def umask():
    """The process's umask (read by setting it and putting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def check_file_target(path, force=False, flag="--out"):
    """Before any work: `path` can become a file: its folder writable, no folder there, an existing file
    only with force (which replaces a regular file, never a folder)."""
    path = Path(path)
    _probe(path.parent, flag)
    if path.is_dir():
        raise UsageError(f"{flag} {path}: is a folder, not a file; give the file's path (a folder is never "
                         f"replaced)")
    if os.path.lexists(path) and not path.is_file():
        raise UsageError(f"{flag} {path}: exists and is not a regular file; refusing to replace it")
    if os.path.lexists(path) and not force:
        raise UsageError(f"{flag} {path}: exists; pass --force to replace it")


@contextlib.contextmanager
def atomic_file(path, replace=True):
    """Yield a temporary file's path beside `path`; once the block ends it is flushed to disk (fsync), given
    the mode 0o666 & ~umask and renamed to `path`, replacing a file there when `replace` (else
    FileExistsError if one appeared). On any error the temporary file is removed and `path` is as it was."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".part")
    os.close(fd)
    try:
        yield Path(tmp)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(tmp, 0o666 & ~umask())
        if replace:
            os.replace(tmp, path)
        else:
            rename_noreplace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
