# Two entry points (see README): `make demo` grows the default ear, `make test` runs every test
# (the documentation's strict build among them; `make test-fast` all but those marked slow).
# `make docs` builds the site into site/.
# Each creates a local virtual environment in .venv with everything spica needs.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-fast bench docs clean

$(STAMP): pyproject.toml Makefile
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test,usd,docs,render]'
	# compile the numba kernels now, for both cache locations used (beside the sources for a
	# plain `spica`, $(VENV)/numba-cache for test and bench): the first run then loads them
	$(BIN)/python -m spica.commands.warm > /dev/null || echo "numba warm-up failed: kernels compile on first use"
	NUMBA_CACHE_DIR=$(CURDIR)/$(VENV)/numba-cache $(BIN)/python -m spica.commands.warm > /dev/null || echo "numba warm-up failed"
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/spica grow

# every test, spread over the machine's cores (at most 4 processes), a test file to a process: a file's
# shared grows (module fixtures) are made once; then, alone, the tests that stop a process at a chosen moment
test: $(STAMP)
	bash tools/setup-test-tools.sh
	VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow NUMBA_CACHE_DIR=$(CURDIR)/$(VENV)/numba-cache $(BIN)/python -m pytest -q -n auto --maxprocesses 4 --dist loadfile -m "not alone"
	VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow NUMBA_CACHE_DIR=$(CURDIR)/$(VENV)/numba-cache $(BIN)/python -m pytest -q -m alone

# the quick loop: every test but those marked slow (the full grows, clusters, browser, Blender),
# spread over the machine's cores (pytest-xdist)
test-fast: $(STAMP)
	bash tools/setup-test-tools.sh
	VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow NUMBA_CACHE_DIR=$(CURDIR)/$(VENV)/numba-cache $(BIN)/python -m pytest -q -m "not slow" -n auto

docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/python -m mkdocs build --strict --site-dir site

bench: $(STAMP)
	VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow NUMBA_CACHE_DIR=$(CURDIR)/$(VENV)/numba-cache $(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) spica-out site
