# LUCID: the two commands are `make demo` and `make test`; both set up .venv first.
SHELL := /bin/bash
VENV  ?= .venv
PY    := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# Runtime environment: telemetry off, Dr.Jit on LLVM 19, caches inside the repo.
export DO_NOT_TRACK := true
export PREFECT_SERVER_ANALYTICS_ENABLED := false
export MLFLOW_DISABLE_TELEMETRY := true
export HF_HUB_OFFLINE := 1
export TRANSFORMERS_OFFLINE := 1
export TOKENIZERS_PARALLELISM := false
export DRJIT_LIBLLVM_PATH ?= /usr/lib/x86_64-linux-gnu/libLLVM.so.19.1
export DRJIT_CACHE_DIR ?= $(CURDIR)/data/.drjit_cache
export PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS := 60

.PHONY: install demo test clean

$(STAMP): pyproject.toml constraints.txt scripts/install_system.sh
	bash scripts/install_system.sh
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -c constraints.txt -e '.[dev]'
	touch $(STAMP)

install: $(STAMP)

demo: install
	mkdir -p data/.drjit_cache
	$(VENV)/bin/lucid demo

test: install
	mkdir -p data/.drjit_cache
	$(VENV)/bin/python -m pytest -q

clean:
	rm -rf $(VENV) data/demo data/lake data/.drjit_cache
