# exogen: `make run` and `make test` do all their own set-up (a virtualenv in .venv).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip
SCENARIO ?= hgo-do
CORE_SOURCES := $(wildcard generated/*.c generated/*.h generated/*.pxi generated/*.py) \
                $(wildcard src/exogen/*.pyx src/exogen/native/*) src/exogen/models/lanes.py setup.py pyproject.toml

.PHONY: all install install-test derive check-generated build run test docs bench bench-pinocchio bench-passive bench-derive bench-build embedded embedded-size fuzz clean

all: test

$(VENV)/.created:
	$(PYTHON) -m venv --system-site-packages $(VENV)
	$(PIP) install --quiet --upgrade "pip>=23" "setuptools>=64" "Cython>=3.0" "numpy>=1.24" wheel
	touch $@

# Editable install: Python edits apply at once; the extension rebuilds when the C or .pyx changes.
$(VENV)/.installed: $(VENV)/.created $(CORE_SOURCES)
	$(PIP) install --quiet --no-build-isolation -e .
	touch $@

$(VENV)/.installed-test: $(VENV)/.installed
	$(PIP) install --quiet --no-build-isolation -e ".[test,plot]"
	touch $@

# derive/ needs sympy only, not the compiled core
$(VENV)/.derive: $(VENV)/.created
	$(PIP) install --quiet "sympy>=1.12"
	touch $@

install: $(VENV)/.installed
install-test: $(VENV)/.installed-test

build: $(VENV)/.installed
	$(PY) setup.py --quiet build_ext --inplace

## derive: regenerate generated/ from derive/ (needs sympy)
derive: $(VENV)/.derive
	$(PY) -m derive --out generated

## check-generated: re-derive into a temporary folder; fail with a diff if generated/ is stale
check-generated: $(VENV)/.derive
	@tmp=$$(mktemp -d) && $(PY) -m derive --out $$tmp --quiet && \
	  if diff -ru -x __pycache__ generated $$tmp; then echo "generated/ is up to date"; rm -rf $$tmp; \
	  else echo "generated/ is stale: run 'make derive' and commit" >&2; rm -rf $$tmp; exit 1; fi

## run: install, run the main scenario and print its metrics
run: $(VENV)/.installed
	$(PY) -m exogen.run $(SCENARIO) --force

## test: install the test and plot extras and run the suite
test: $(VENV)/.installed-test
	$(PY) -m pytest -q

## docs: regenerate docs/scenario-keys.md from the schema (tests/test_docs.py fails when it is stale)
docs: $(VENV)/.installed
	$(PY) -m exogen.scenario.keys > docs/scenario-keys.md.tmp && mv docs/scenario-keys.md.tmp docs/scenario-keys.md

# the bench extra (the peers, Pinocchio); where it does not install, its peers are skipped with a line
$(VENV)/.installed-bench: $(VENV)/.installed-test
	$(PIP) install --quiet --no-build-isolation -e ".[test,plot,bench]" || \
	  echo "the bench extra did not install: make bench skips the peers it lacks"
	touch $@

## bench: generated kernels vs the numpy reference and the peers (writes bench/results.json, docs/benchmarks.md)
bench: $(VENV)/.installed-bench
	$(PY) bench/bench.py

## bench-pinocchio: generated forward dynamics vs Pinocchio's ABA in C++, n = 2..7 (bench/pinocchio.json, docs)
bench-pinocchio: $(VENV)/.installed-bench
	$(PY) bench/pinocchio_aba.py

## bench-passive: the passive plant per right-hand side, PyDy's generated C vs exogen's loop (bench/passive_pydy.json, docs)
bench-passive: $(VENV)/.installed-bench
	$(PY) bench/passive_pydy.py

## bench-compare: this build against REF's (default 0057b72), interleaved rounds (writes bench/compare.json)
REF ?= 0057b72
.PHONY: bench-compare
bench-compare: $(VENV)/.installed-test
	$(PY) bench/compare_builds.py --ref $(REF) $(if $(CALLGRIND),--callgrind)

## bench-derive: derive time (CPU s), solve form and operation counts of n-link chains, n = 2..7 (SIZES= for others) (writes bench/derive_scaling.json)
bench-derive: $(VENV)/.derive
	$(PY) bench/derive_scaling.py $(if $(SIZES),--sizes $(SIZES))

## bench-build: a model file by path: first use (derive + compile + run) and cached load for n = 2..7, and a copy
## of exo3 by path against the shipped exo3 in instructions per step (callgrind) (writes bench/build_cost.json, docs)
bench-build: $(VENV)/.installed-test
	$(PY) bench/build_cost.py $(if $(SIZES),--sizes $(SIZES))

## embedded: build and run the one board example (examples/embedded/board.c) for every model of models/, in double
## and in float (NAME_controller.c with -DEXO_SINGLE), with the flatness law and with the state feedback
## (-DEXO_BOARD_STATE_FEEDBACK), against generated/ (strict C99, any warning fails);
## EMBEDDED_MODELS, EMBEDDED_SRC and EMBEDDED_OUT name other models, their generated folder and the build folder
EMBEDDED_CFLAGS := -std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wshadow -Wdouble-promotion \
                   -Wcast-qual -Wstrict-prototypes -O2
EMBEDDED_MODELS ?= $(sort $(basename $(notdir $(wildcard models/*.toml))))
EMBEDDED_SRC ?= generated
EMBEDDED_OUT ?= build
embedded:
	mkdir -p $(EMBEDDED_OUT)
	for m in $(EMBEDDED_MODELS); do \
	  M=$$(echo $$m | tr a-z A-Z); \
	  for v in "" _f32; do for law in "" -sf; do \
	    V=$$(echo $$v | tr a-z A-Z); single=$${v:+-DEXO_SINGLE}; sf=$${law:+-DEXO_BOARD_STATE_FEEDBACK}; \
	    $(CC) $(EMBEDDED_CFLAGS) $$single $$sf -I $(EMBEDDED_SRC) -I examples/embedded \
	      -DEXO_BOARD_HEADER="\"$${m}_controller$$v.h\"" -DEXO_BOARD_NS=$$m$$v -DEXO_BOARD_NSU=$$M$$V \
	      examples/embedded/board.c examples/embedded/gait.c $(EMBEDDED_SRC)/$${m}_controller.c -lm \
	      -o $(EMBEDDED_OUT)/$$m$$v$$law-board && \
	    echo "$(EMBEDDED_OUT)/$$m$$v$$law-board:" && $(EMBEDDED_OUT)/$$m$$v$$law-board || exit 1; \
	  done; done; \
	done

## embedded-size: every model's controller for a Cortex-M4F: code, data and stack into docs/embedded-size.md
## (needs gcc-arm-none-eabi, or ARM_CC and ARM_SIZE; without it, one error line and nothing written)
embedded-size:
	sh examples/embedded/size-table.sh docs/embedded-size.md build/m4

## fuzz: the property test that reaches the integrator (tests/test_fuzz.py), fresh examples for five minutes
## (FUZZ_SECONDS=); CI runs its small fixed-seed form in the test suite, not this
FUZZ_SECONDS ?= 300
fuzz: $(VENV)/.installed-test
	$(PY) tests/test_fuzz.py $(FUZZ_SECONDS)

clean:
	rm -rf build $(VENV) src/exogen/*.so src/exogen/_built src/exogen/_native.c src/exogen/_lanes.c src/*.egg-info
