# rvc developer commands. `make demo` and `make test` work from a fresh clone on Debian 12:
# they install deps/apt.txt (what is missing), create .venv, build and install rvc into it.
PYTHON ?= python3
JOBS ?= 2
VENV := .venv
PY := $(VENV)/bin/python
BUILD_PY := build/py
BUILD_ASAN := build/asan
OUT ?= out
export CMAKE_BUILD_PARALLEL_LEVEL := $(JOBS)

.PHONY: all deps deps-python venv setup build docs install-cpp test-install test test-fast test-cpp test-asan test-python test-python-fast check-stubs stubs lint format tidy demo bench clean

all: build

# apt-get install of the packages among $(1) that dpkg does not list as installed.
define apt_install
	@missing=$$(for p in $(1); do \
	  dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null | grep -q 'ok installed' || echo "$$p"; done); \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing" $$missing; \
	  SUDO=; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi
endef

# What the virtualenv needs (Python, its headers, a compiler), then the rest of deps/apt.txt.
PY_DEPS := build-essential python3 python3-dev python3-venv
deps-python:
	$(call apt_install,$(PY_DEPS))

APT_PACKAGES = $(shell sed -e 's/\#.*//' deps/apt.txt)
deps: deps-python
	$(call apt_install,$(APT_PACKAGES))

# The virtualenv holds the build requirements, the runtime and the test dependencies (with the
# optional Dask and Open3D integrations and the documentation tools, which the tests cover),
# all read from pyproject.toml.
$(VENV)/.stamp: pyproject.toml | deps-python
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q ninja $$($(PY) tools/requirements.py build runtime test dask docs open3d)
	touch $@

venv: deps-python $(VENV)/.stamp

# The Debian packages and the virtualenv at once: both wait on the network more than on the
# CPU, and pip needs only Python and a compiler from apt.
setup:
	@$(MAKE) --no-print-directory -j2 deps venv

# Non-editable install with a persistent build directory: CMake and Ninja rebuild only
# what changed.
build: setup
	$(PY) -m pip install -q --no-build-isolation --no-deps \
	  -Cbuild-dir=$(BUILD_PY) -Ccmake.define.RVC_BUILD_TESTS=ON .

# The C++ package (headers, libraries, CMake config) from the build above into PREFIX.
PREFIX ?= build/prefix
install-cpp: build
	cmake --install $(BUILD_PY) --component rvc_dev --prefix $(abspath $(PREFIX)) > /dev/null
	@echo "rvc C++ package installed in $(abspath $(PREFIX))"

# A downstream C++ project (examples/cpp) configured and built against a fresh prefix only,
# run, and its printed numbers compared with the Python module's.
EXAMPLE_PREFIX := build/example-prefix
EXAMPLE_BUILD := build/example
test-install: build
	rm -rf $(EXAMPLE_PREFIX) $(EXAMPLE_BUILD)
	$(MAKE) --no-print-directory install-cpp PREFIX=$(EXAMPLE_PREFIX)
	cmake -S examples/cpp -B $(EXAMPLE_BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV)/bin/ninja) \
	  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=$(abspath $(EXAMPLE_PREFIX)) > /dev/null
	cmake --build $(EXAMPLE_BUILD)
	$(PY) tools/check_cpp_example.py $(EXAMPLE_BUILD)/rvc_example

test-cpp: build
	ctest --test-dir $(BUILD_PY) --output-on-failure -j$(JOBS)

# The C++ tests once more under AddressSanitizer + UndefinedBehaviorSanitizer, built at -O1
# with line tables only (-g1): stack traces keep file and line, the build takes half the time.
test-asan: setup
	cmake -S . -B $(BUILD_ASAN) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV)/bin/ninja) \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DRVC_SANITIZE=ON -DRVC_BUILD_TESTS=ON -DRVC_BUILD_PYTHON=OFF > /dev/null
	cmake --build $(BUILD_ASAN) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(abspath tools/lsan.supp) \
	  ctest --test-dir $(BUILD_ASAN) --output-on-failure -j$(JOBS)

# Type stubs are generated from the built module; the committed ones must not drift.
stubs: build
	$(PY) tools/stubs.py write

check-stubs: build
	$(PY) tools/stubs.py check

# The tests run on $(JOBS) worker processes (pytest-xdist); those marked serial run alone after.
test-python: build
	$(PY) -m pytest -q -n $(JOBS) -m "not serial"
	$(PY) -m pytest -q -m serial

# Everything but the tests marked slow (the simulated cell end to end, reconstruction from photos).
test-python-fast: build
	$(PY) -m pytest -q -n $(JOBS) -m "not slow and not serial"
	$(PY) -m pytest -q -m "serial and not slow"

CXX_SOURCES = $(shell git ls-files '*.cpp' '*.hpp')

# Lint: ruff (rules and format), clang-format, spelling (codespell).
lint: venv
	$(VENV)/bin/ruff check python tests bench tools docs/*.py docs/examples
	$(VENV)/bin/ruff format --check python tests bench tools docs/*.py docs/examples
	@$(VENV)/bin/clang-format --dry-run -Werror $(CXX_SOURCES) && echo "clang-format: $(words $(CXX_SOURCES)) files formatted"
	$(VENV)/bin/codespell python cpp tests bench tools apps examples cmake docs/*.py docs/*.md docs/guides docs/examples README.md

# Rewrite the sources in the project's style.
format: venv
	$(VENV)/bin/ruff check --fix python tests bench tools docs/*.py docs/examples
	$(VENV)/bin/ruff format python tests bench tools docs/*.py docs/examples
	$(VENV)/bin/clang-format -i $(CXX_SOURCES)

# clang-tidy with the checks of .clang-tidy on every C++ source of the build (slow: minutes).
# Boost's MPL headers (pulled in by PCL) trip a clang 18 diagnostic that gcc does not have.
tidy: build
	printf '%s\n' $(filter %.cpp,$(CXX_SOURCES)) | xargs -P$(JOBS) -n4 $(VENV)/bin/clang-tidy -p $(BUILD_PY) --quiet \
	  --extra-arg=-Wno-enum-constexpr-conversion

test: lint test-cpp test-asan test-install check-stubs test-python

test-fast: lint test-cpp check-stubs test-python-fast

# The documentation site (Sphinx): guides, the examples gallery (run while building) and the
# API reference from the docstrings, into docs/_build/html. Warnings are errors.
DOCS_OUT := docs/_build/html
docs: build
	$(PY) -m sphinx -W --keep-going -q -b html -j $(JOBS) docs $(DOCS_OUT)
	@echo "docs: $(abspath $(DOCS_OUT))/index.html"

demo: build
	$(VENV)/bin/rvc demo --out $(OUT)

bench: build
	$(PY) -m pip install -q $$($(PY) tools/requirements.py bench)
	cmake --build $(BUILD_PY) --target rvc_traj_bench rvc_time_optimal_bench rvc_robot_bench rvc_vision_bench
	$(BUILD_PY)/rvc_traj_bench
	$(BUILD_PY)/rvc_time_optimal_bench
	$(BUILD_PY)/rvc_robot_bench
	$(BUILD_PY)/rvc_vision_bench
	$(PY) bench/run.py

clean:
	rm -rf build $(OUT)
