"""The model cache: a model file loaded by path, derived and compiled on first use (docs/guide.md).

An entry is a folder CACHE/models/NAME-KEY/ (CACHE: $EXOGEN_CACHE, else the
user's cache folder, e.g. ~/.cache/exogen). KEY is a hash of the model file's
bytes, exogen's version, the derivation's own sources, the C compiler and the
scalar flags; inside it, src/ (what exogen.derive writes for the file), the
scalar library and one lane library per SIMD target (its flags are its own
part of the key: exogen.models.build.library names it by target), and manifest.json,
which lists every file with its sha256. An entry is trusted only through
its manifest: a manifest is written last, atomically, after every file it
names, and a load checks every digest (a truncated or altered entry is
rebuilt). Builders take an exclusive lock per entry (fcntl.flock), so N
processes asking for the same new model end with one valid entry; a build
killed half-way leaves a .tmp-* folder that no load trusts and the next
build of that entry removes. Nothing is written outside CACHE; nothing there
that exogen did not write is removed (`exogen-cache clear` removes entries
and temporary folders by their names only). Each machine builds into its
own cache: nothing assumes a shared disk.
"""
import ast
import fcntl
import hashlib
import json
import logging
import os
import secrets
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path

from . import build
from .._version import __version__

log = logging.getLogger("exogen")
FORMAT = 1                      # of manifest.json
MAX_MODEL_BYTES = 1 << 20       # a model file larger than this is refused before it is read


def folder() -> Path:
    """The cache folder: $EXOGEN_CACHE, else the platform's user cache folder for exogen (platformdirs)."""
    env = os.environ.get("EXOGEN_CACHE")
    if env:
        return Path(env).expanduser().absolute()
    import platformdirs
    return Path(platformdirs.user_cache_dir("exogen", appauthor=False))


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


_DERIVE_DIGEST = None


def _derive_digest():
    """sha256 of exogen.derive's sources and templates: a change to the derivation is a new key."""
    global _DERIVE_DIGEST
    if _DERIVE_DIGEST is None:
        from importlib import resources
        h = hashlib.sha256()
        root = resources.files("exogen.derive")
        for p in sorted(list(root.iterdir()) + list((root / "templates").iterdir()), key=lambda p: p.name):
            if p.is_file() and p.name.endswith((".py", ".c")):
                h.update(p.name.encode() + b"\0" + p.read_bytes())
        _DERIVE_DIGEST = h.hexdigest()
    return _DERIVE_DIGEST


def key(text: bytes, cmd) -> str:
    """The entry's key: the model file, exogen's version and derivation, the compiler and its scalar flags."""
    parts = [b"exogen " + __version__.encode(), _derive_digest().encode(), build.compiler_id(cmd).encode(),
             repr(build.scalar_flags()).encode(), hashlib.sha256(text).hexdigest().encode()]
    return hashlib.sha256(b"\n".join(parts)).hexdigest()[:32]


def read_model(path: Path) -> bytes:
    """The bytes of a model file: a regular file of at most MAX_MODEL_BYTES (ModelError otherwise)."""
    from ..errors import ModelError
    try:
        st = path.stat()
    except OSError as e:
        raise ModelError(f"{path}: no such model file ({e.strerror})") from None
    if not path.is_file():
        raise ModelError(f"{path}: not a regular file; a model file is a .toml file")
    if st.st_size > MAX_MODEL_BYTES:
        raise ModelError(f"{path}: {st.st_size} bytes; a model file has at most {MAX_MODEL_BYTES}")
    return path.read_bytes()


def local_copy(path: str, text: bytes) -> str:
    """`path` if it holds `text`, else a copy of `text` under the cache (sources/HASH/NAME.toml, written
    atomically): where a process on another machine finds the model file that a pickled scenario named."""
    try:
        if Path(path).read_bytes() == text:
            return path
    except OSError:
        pass
    digest = hashlib.sha256(text).hexdigest()[:32]
    copy = folder() / "sources" / digest / Path(path).name
    if not copy.is_file() or copy.read_bytes() != text:
        copy.parent.mkdir(parents=True, exist_ok=True)
        tmp = copy.with_name(f".tmp-{copy.name}-{os.getpid()}-{secrets.token_hex(4)}")
        tmp.write_bytes(text)
        os.replace(tmp, copy)
    return str(copy)


class Entry:
    """One valid cache entry: its folder, the model's metadata (plain data) and its libraries."""

    def __init__(self, path: Path, manifest: dict):
        self.path, self.manifest = path, manifest
        self.name = manifest["name"]
        self.src = path / "src"
        self.meta = read_literal(self.src / f"{self.name}_meta.py", "META")

    def library(self, target=None) -> Path:
        return self.path / build.library(self.name, target)


def read_literal(path: Path, variable: str):
    """The value of `variable = <literal>` in a generated file, parsed as a literal (no code runs)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.Assign) and [getattr(t, "id", None) for t in node.targets] == [variable]:
            return ast.literal_eval(node.value)
    raise ValueError(f"{path}: no {variable}")


def _valid(path: Path, k: str, target=None):
    """The Entry at path if its manifest has key k and every file it lists (and the lane library of
    `target`, if given) has its digest; else None."""
    try:
        manifest = json.loads((path / "manifest.json").read_text())
        if manifest.get("format") != FORMAT or manifest.get("key") != k:
            return None
        files = manifest["files"]
        if target is not None and build.library(manifest["name"], target) not in files:
            return None
        if any(_sha256(path / rel) != digest for rel, digest in files.items()):
            return None
        return Entry(path, manifest)
    except (OSError, ValueError, KeyError, TypeError, SyntaxError):
        return None


@contextmanager
def _locked(lock: Path):
    """An exclusive lock on the file lock (created), held for the block."""
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)


def _write_manifest(path: Path, manifest: dict):
    """manifest.json written atomically (a temporary file, fsync, rename)."""
    tmp = path / f".manifest.{os.getpid()}.{secrets.token_hex(4)}"
    with open(tmp, "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path / "manifest.json")


def _remove(path: Path):
    """Remove a folder of exogen's cache (an entry or a temporary folder): renamed aside first, so that no
    half-removed entry is ever seen under its name."""
    if path.exists():
        aside = path.with_name(f".tmp-rm-{path.name}-{os.getpid()}-{secrets.token_hex(4)}")
        os.replace(path, aside)
        shutil.rmtree(aside, ignore_errors=True)


def _derive(text: bytes, name: str, work: Path):
    """exogen.derive on a copy of the model file (what is derived is what was hashed), in a child process
    (its hash seed fixed: the derivation is deterministic); BuildError with its log on failure."""
    copy = work / f"{name}.toml"
    copy.write_bytes(text)
    logfile = work / "derive.log"
    with open(logfile, "w") as f:
        done = subprocess.run([sys.executable, "-m", "exogen.derive", str(copy), "--out", str(work / "src"),
                               "--quiet"], stdout=f, stderr=subprocess.STDOUT, env={**os.environ,
                                                                                   "PYTHONHASHSEED": "0"})
    if done.returncode != 0:
        raise build.BuildError(f"deriving model {name} failed (exit {done.returncode}); log: {logfile}")
    copy.unlink()
    logfile.unlink()


def _build(text, name, k, cmd, target, final: Path):
    """Derive and compile a new entry in a temporary folder beside final, then rename it into place."""
    work = final.with_name(f".tmp-{final.name}-{os.getpid()}-{secrets.token_hex(4)}")
    work.mkdir(parents=True)
    t0 = time.perf_counter()
    log.info("building model %s into the cache (first use): %s", name, final)
    _derive(text, name, work)
    jobs = [None] + ([target] if target else [])
    with ThreadPoolExecutor(max_workers=len(jobs)) as pool:
        list(pool.map(lambda t: build.compile_library(work / "src", name, work / build.library(name, t), t, cmd),
                      jobs))
    files = {str(p.relative_to(work)): _sha256(p) for p in sorted(work.rglob("*")) if p.is_file()}
    _write_manifest(work, {"format": FORMAT, "key": k, "name": name, "files": files,
                           "built": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "seconds": time.perf_counter() - t0})
    _remove(final)
    os.replace(work, final)
    log.info("built model %s in %.1f s", name, time.perf_counter() - t0)


def _add_lanes(entry: Entry, target, cmd):
    """Compile the entry's lane library of `target` and add it to its manifest (under the entry's lock)."""
    out = entry.library(target)
    tmp = out.with_name(f".tmp-{out.name}-{os.getpid()}-{secrets.token_hex(4)}")
    build.compile_library(entry.src, entry.name, tmp, target, cmd)
    os.replace(tmp, out)
    files = {**entry.manifest["files"], out.name: _sha256(out)}
    _write_manifest(entry.path, {**entry.manifest, "files": files})


def cached(path: Path, text: bytes):
    """The valid entry of the model file at path (its bytes `text`) if the cache has one, else None (also
    when its name cannot be read, is not the file's, or there is no compiler: the caller then validates the
    file and builds it). It needs no SymPy: a cached load imports none."""
    try:
        import tomllib
        name = tomllib.loads(text.decode("utf-8")).get("name")
        if not isinstance(name, str) or not name.isidentifier() or name != path.stem:
            return None
        k = key(text, build.compiler())
    except (ValueError, build.BuildError):
        return None
    return _valid(folder() / "models" / f"{name}-{k}", k)


def ensure(path: Path, name: str, text: bytes, target=None) -> Entry:
    """The valid entry of the model file `path` (its bytes `text`, its model `name`), built if missing,
    incomplete or corrupted; with `target`, its lane library of that SIMD target too."""
    cmd = build.compiler()
    k = key(text, cmd)
    root = folder() / "models"
    final = root / f"{name}-{k}"
    entry = _valid(final, k, target)
    if entry is not None:
        return entry
    root.mkdir(parents=True, exist_ok=True)
    with _locked(root / f".{final.name}.lock"):
        for stale in root.glob(f".tmp-{final.name}-*"):     # builds of this entry that died (we hold its lock)
            shutil.rmtree(stale, ignore_errors=True)
        entry = _valid(final, k)
        if entry is None:
            _build(text, name, k, cmd, target, final)
            entry = _valid(final, k)
        if entry is not None and target is not None and _valid(final, k, target) is None:
            _add_lanes(entry, target, cmd)
        entry = _valid(final, k, target)
    if entry is None:
        raise build.BuildError(f"{final}: the cache entry did not verify after its build")
    return entry


def entries():
    """[(folder, manifest or None)] of every entry folder in the cache (None: not a valid manifest)."""
    root = folder() / "models"
    out = []
    for p in sorted(root.iterdir()) if root.is_dir() else []:
        if p.is_dir() and not p.name.startswith("."):
            try:
                out.append((p, json.loads((p / "manifest.json").read_text())))
            except (OSError, ValueError):
                out.append((p, None))
    return out


def clear():
    """Remove every entry, temporary folder and lock file of the cache's models/ folder that exogen names
    (NAME-KEY, .tmp-*, .NAME-KEY.lock); returns how many were removed. Anything else is left."""
    root = folder() / "models"
    removed = 0
    for p in sorted(root.iterdir()) if root.is_dir() else []:
        ours = (p.is_dir() and (p.name.startswith(".tmp-") or (p / "manifest.json").exists()
                                or _is_entry_name(p.name))) or (p.is_file() and p.name.endswith(".lock")
                                                                 and _is_entry_name(p.name[1:-5]))
        if ours:
            shutil.rmtree(p, ignore_errors=True) if p.is_dir() else p.unlink()
            removed += 1
    return removed


def _is_entry_name(name):
    stem, _, k = name.rpartition("-")
    return bool(stem) and len(k) == 32 and all(c in "0123456789abcdef" for c in k)
