"""Build a copy of the repository with a model file it does not ship (models/chain4.toml), for
tests/test_one_path.py: copy, derive, build in place. Started by tests/conftest.py with the session.

    python chain4_build.py DEST       # DEST/repo: the copy; DEST/done: written when it is built
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHAIN4 = '''\
# A 4-link planar chain for the test: exo2's thigh and shank, then a foot and a toe (made-up numbers).
name = "chain4"
description = "thigh, shank, foot and toe: a model file the repository does not ship"
g = 9.81

[[links]]
name = "thigh"
mass = 3.0
length = 0.5
com = 0.25
inertia = 0.05

[[links]]
name = "shank"
mass = 2.0
length = 0.4
com = 0.2
inertia = 0.02

[[links]]
name = "foot"
mass = 0.8
length = 0.25
com = 0.12
inertia = 0.01

[[links]]
name = "toe"
mass = 0.3
length = 0.1
com = 0.05
inertia = 0.002

[[joints]]
name = "hip"
sign = 1

[[joints]]
name = "knee"
sign = -1

[[joints]]
name = "ankle"
sign = 1
rest_deg = 90

[[joints]]
name = "toe"
sign = -1

[interaction]
link = "toe"
point = "com"
k = [[0.1, 0.1], [0.2, 0.2], [0.1, 0.1], [0.05, 0.05]]
'''



def copy_repository(dest):
    """The repository without its virtualenv, build products and compiled extension; exogen.generated and
    exogen.scenarios linked into the package as setup.py's package_dir maps them in an installed copy."""
    shutil.copytree(ROOT, dest, symlinks=True, ignore=shutil.ignore_patterns(
        ".venv", "build", ".git", "*.so", "_native.c", "_cpu.c", "__pycache__", ".pytest_cache"))
    (dest / "src" / "exogen" / "generated").symlink_to(dest / "generated", target_is_directory=True)
    (dest / "src" / "exogen" / "scenarios").symlink_to(dest / "scenarios", target_is_directory=True)


def main(dest):
    dest = Path(dest)
    repo = dest / "repo"
    copy_repository(repo)
    (repo / "models" / "chain4.toml").write_text(CHAIN4)
    steps = ([sys.executable, "-m", "derive", "--out", "generated", "--quiet"], {"PYTHONPATH": str(repo)}), \
        ([sys.executable, "setup.py", "-q", "build_ext", "--inplace", "-j", "2"], {"PYTHONPATH": str(repo / "src")})
    for cmd, env in steps:
        res = subprocess.run(cmd, cwd=repo, env={**os.environ, **env}, capture_output=True, text=True)
        if res.returncode != 0:
            (dest / "failed").write_text(f"{' '.join(cmd)}: exit {res.returncode}\n{res.stderr[-4000:]}")
            return 1
    (dest / "done").write_text(str(repo))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
