"""What a model loaded by path costs (issue 28): `make bench-build`.

For n = 2..7 (--sizes), an n-link model file that exogen does not ship, in a fresh process and an empty
cache (EXOGEN_CACHE in a temporary folder): the wall time from `import exogen` to the first finished run
(derive + compile + a 1 s nominal run: the first use), then, in another fresh process, the cached load
(exogen.model(PATH) and its kernel table, the manifest's digests checked) and the same run. Then, under
callgrind, the instructions per RK4 step of a copy of exo3 loaded by path against the shipped exo3
(exo3-hgo-do-fb, inside the compiled run function, a 1 s and an 11 s run: the difference over the extra
10,000 steps, so that start-up cancels). Writes bench/build_cost.json and the section of docs/benchmarks.md between its markers.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from compare_builds import machine  # noqa: E402
from peers import section_file, write_section  # noqa: E402

SECTION = "build"
#: the child: first use (or cached load) of the model file argv[1], then a run of scenario file argv[2]
CHILD = """\
import json, sys, time
t0 = time.perf_counter()
import exogen
t1 = time.perf_counter()
m = exogen.model(sys.argv[1])
m.kernels
t2 = time.perf_counter()
res = exogen.simulate(exogen.load_scenario(sys.argv[2]))
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "load": t2 - t1, "run": t3 - t2, "total": t3 - t0, "steps": len(res.t)}))
"""
#: the child for callgrind: scenario argv[1] with model_file argv[2], run argv[3] seconds
STEPS = """\
import sys, exogen
sc = exogen.load_scenario(sys.argv[1], [f"model_file={sys.argv[2]!r}", f"simulation.duration={sys.argv[3]}"])
exogen.simulate(sc)
"""


def model_file(n):
    """An n-link chain (signs alternating, made-up numbers), force at the last link's end."""
    links = "".join(f'[[links]]\nname = "link{i + 1}"\nmass = {1.0 + 0.1 * i}\nlength = 0.4\ncom = 0.2\n'
                    f"inertia = 0.02\n\n" for i in range(n))
    joints = "".join(f'[[joints]]\nname = "joint{i + 1}"\nsign = {(1, -1)[i % 2]}\n\n' for i in range(n))
    k = ", ".join("[0.1, 0.1]" for _ in range(n))
    return (f'name = "chain{n}"\ndescription = "an {n}-link chain (bench/build_cost.py)"\n\n{links}{joints}'
            f'[interaction]\nlink = "link{n}"\npoint = "end"\nk = [{k}]\n')


def scenario(n):
    """A 1 s nominal run of chain{n}.toml: the paper's sine on every joint, the load from 0.5 s."""
    rows = ", ".join("[0.1, 0.1]" for _ in range(n))
    return (f'name = "chain{n}-run"\nmodel_file = "chain{n}.toml"\nmode = "nominal"\n'
            f"[reference]\namp = 0.5\nfreq = 0.4\noffset = 0.4\n"
            f"[controller]\nTp = 0.5\nalpha = 8.0\ntheta = 10.0\nhgo_uses_tauhat = false\n"
            f"[initial]\nx = [{', '.join(['0.1, 0.0'] * n)}]\nxhat = [{', '.join(['0.0'] * (2 * n))}]\n"
            f'[interaction]\ndelay = "taylor"\nr = [{rows}]\n'
            f"[disturbance]\ntau_load = 0.1\nt_on = 0.5\n[simulation]\nh = 0.001\nduration = 1.0\n")


def timed(folder, n, cache):
    out = subprocess.run([sys.executable, "-c", CHILD, str(folder / f"chain{n}.toml"), str(folder / "run.toml")],
                         capture_output=True, text=True, env={**os.environ, "EXOGEN_CACHE": str(cache)}, cwd=folder)
    if out.returncode != 0:
        raise SystemExit(f"chain{n}: {out.stderr[-2000:]}")
    return json.loads(out.stdout)


def sizes_rows(sizes, work):
    rows = []
    for n in sizes:
        folder = work / f"n{n}"
        folder.mkdir()
        (folder / f"chain{n}.toml").write_text(model_file(n))
        (folder / "run.toml").write_text(scenario(n))
        first, again = timed(folder, n, work / f"cache{n}"), timed(folder, n, work / f"cache{n}")
        rows.append({"n": n, "first_use_s": first["total"], "first_load_s": first["load"],
                     "cached_load_s": again["load"], "cached_total_s": again["total"], "import_s": again["import"]})
        print(f"n = {n}: first use {first['total']:.1f} s (derive + compile {first['load']:.1f} s), cached load "
              f"{again['load'] * 1e3:.0f} ms", file=sys.stderr, flush=True)
    return rows


def instructions(model, seconds, cache):
    """Instructions (callgrind) inside the compiled run function (exogen._native.run, the kernels it calls
    included) of a process running exo3-hgo-do-fb on `model` for `seconds`."""
    env = {**os.environ, "EXOGEN_CACHE": str(cache), "PYTHONHASHSEED": "0"}
    subprocess.run([sys.executable, "-c", STEPS, "exo3-hgo-do-fb", model, "0.01"], check=True, env=env,
                   capture_output=True)                         # built into the cache before it is counted
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "cg.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                        "--toggle-collect=__pyx_pw_6exogen_*run", sys.executable, "-c", STEPS,
                        "exo3-hgo-do-fb", model, str(seconds)], check=True, capture_output=True, env=env)
        for line in out.read_text().splitlines():
            if line.startswith("summary:") or line.startswith("totals:"):
                return int(line.split()[1])
    raise SystemExit("callgrind gave no totals")


def per_step(work):
    """Instructions per RK4 step of the shipped exo3 and of a copy of its model file loaded by path."""
    copy = work / "copy" / "exo3.toml"
    copy.parent.mkdir()
    shutil.copy(ROOT / "models" / "exo3.toml", copy)
    out = {}
    for label, model in (("shipped", "exo3"), ("by_path", str(copy))):
        short, long = (instructions(model, s, work / "cache-copy") for s in (1.0, 11.0))
        out[label] = (long - short) / 10000          # 10 s more at h = 1 ms
    out["ratio"] = out["by_path"] / out["shipped"]
    return out


def markdown(result):
    lines = ["| n | first use: derive + compile + 1 s run [s] | of it derive + compile [s] | cached load [ms] |",
             "|---:|---:|---:|---:|"]
    lines += [f"| {r['n']} | {r['first_use_s']:.1f} | {r['first_load_s']:.1f} | {r['cached_load_s'] * 1e3:.0f} |"
              for r in result["rows"]]
    steps = result.get("per_step")
    if steps:
        lines += ["", f"exo3-hgo-do-fb, instructions per RK4 step (callgrind): shipped exo3 {steps['shipped']:.0f}, "
                      f"a copy of models/exo3.toml loaded by path {steps['by_path']:.0f} "
                      f"(ratio {steps['ratio']:.4f})."]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 3, 4, 5, 6, 7])
    ap.add_argument("--no-callgrind", action="store_true", help="skip the instructions per step")
    ap.add_argument("--out", default=str(ROOT / "bench" / "build_cost.json"))
    ap.add_argument("--docs", type=section_file(SECTION), default=str(ROOT / "docs" / "benchmarks.md"))
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="exogen-build-cost-") as tmp:
        work = Path(tmp)
        result = {"machine": machine(), "rows": sizes_rows(args.sizes, work)}
        if not args.no_callgrind and shutil.which("valgrind"):
            result["per_step"] = per_step(work)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    write_section(args.docs, SECTION, markdown(result))
    print(markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
