"""The public API is annotated, and mypy (the [tool.mypy] section of pyproject.toml) finds no error in it."""
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

import exogen

ROOT = Path(__file__).resolve().parents[1]
CLASSES = (exogen.Model, exogen.Result, exogen.Stepper, exogen.Controller, exogen.BatchResult, exogen.Scenario,
           exogen.Plant, exogen.Plants)


def mypy(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", *args], capture_output=True, text=True,
                          cwd=cwd)


def public_callables():
    for name in exogen.__all__:
        obj = getattr(exogen, name)
        if inspect.isfunction(obj):
            yield name, obj
    for cls in CLASSES:
        for name, member in vars(cls).items():
            if name.startswith("_") and name != "__init__":
                continue
            if isinstance(member, property):
                member = member.fget
            elif isinstance(member, classmethod):
                member = member.__func__
            if inspect.isfunction(member) and member.__module__.startswith("exogen"):
                yield f"{cls.__name__}.{name}", member


def test_mypy_is_installed():
    assert mypy("--version").returncode == 0, "mypy is missing: pip install -e '.[test]'"


def test_every_public_function_and_method_is_annotated():
    missing = []
    for name, fn in public_callables():
        sig = inspect.signature(fn)
        params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
        missing += [f"{name}({p.name})" for p in params if p.annotation is inspect.Parameter.empty]
        if sig.return_annotation is inspect.Signature.empty:
            missing.append(f"{name} -> ?")
    assert not missing, f"unannotated: {', '.join(missing)}"


def test_mypy_finds_no_error_in_the_public_modules():
    out = mypy()                                  # the files of [tool.mypy] in pyproject.toml
    assert out.returncode == 0, out.stdout + out.stderr


def test_mypy_catches_a_wrong_call(tmp_path):
    """The annotations bind: passing a scenario's name where a Scenario belongs is a type error."""
    bad = tmp_path / "bad.py"
    bad.write_text("import exogen\nexogen.simulate('hgo-do')\nexogen.model('exo2').M([0.1, 0.2], variant=2)\n")
    out = mypy("--config-file", str(ROOT / "pyproject.toml"), str(bad))
    assert out.returncode == 1
    assert 'Argument 1 to "simulate" has incompatible type "str"; expected "Scenario"' in out.stdout, out.stdout
    assert 'Argument "variant" to "M" of "Model" has incompatible type "int"; expected "str"' in out.stdout, out.stdout
