# prompted-explore — `make help` lists the targets.
SHELL := /bin/bash
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
LOCK := requirements.lock
# llama-cpp-python builds from source with CMAKE_ARGS (below); the stamp names the version and the flags,
# so a change of either reinstalls it (pip's own wheel cache ignores CMAKE_ARGS and is never used for it)
LLAMA := $(shell grep -m1 '^llama-cpp-python==' $(LOCK))
LLAMA_BUILD = $(shell printf '%s %s' '$(LLAMA)' '$(CMAKE_ARGS)' | md5sum | cut -c1-12)
STAMP = $(VENV)/.installed-$(LLAMA_BUILD)
LLAMA_WHEELS = $(HOME)/.cache/prompted-explore/llama-wheels/$(LLAMA_BUILD)

.DEFAULT_GOAL := help
ARGS ?=
.PHONY: help install lock chromium train sweep sweep-ray sweep-slurm reproduce-table table tables record eval-proposer mlflow-ui mlflow-server screenshot demo test test-all lint bench eval-scenes scenes clean

help: ## show this help
	@grep -hE '^[a-zA-Z_-]+:.*?## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*?## "}; {printf "  \033[36m%-12s\033[0m %s\n", $$1, $$2}'

# llama-cpp-python builds from source; its default build segfaults in the AMX kernels on these CPUs, and
# llamafile's sgemm (batches of >= 2 tokens) and REPACK (gemm vs gemv) make a token's logits depend on how
# tokens are batched, so the embedded model's drafted answers would not be plain greedy ones
# (guidance/embedded/model.py batch_invariant refuses such a build).
export CMAKE_ARGS ?= -DGGML_NATIVE=OFF -DGGML_AVX2=ON -DGGML_FMA=ON -DGGML_F16C=ON -DGGML_AVX512=OFF -DGGML_AMX_INT8=OFF -DGGML_AMX_TILE=OFF -DGGML_AMX_BF16=OFF -DGGML_LLAMAFILE=OFF -DGGML_CPU_REPACK=OFF

# Exact versions (requirements.lock, `make lock` regenerates it); pyproject.toml keeps the ranges for
# library users. The lock names torch's CPU build (2.13.0+cpu, on this machine's disk in /opt/wheels: a
# bare `torch` pulls a multi-GB CUDA build).
TORCH_WHEELS ?= /opt/wheels
$(STAMP): pyproject.toml $(LOCK)
	@command -v $(PYTHON) >/dev/null || { echo "need $(PYTHON) (pybullet ships Linux wheels up to cp311)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	grep -v '^llama-cpp-python==' $(LOCK) > $(VENV)/requirements-but-llama.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-but-llama.txt
	ls $(LLAMA_WHEELS)/*.whl >/dev/null 2>&1 || { rm -rf $(LLAMA_WHEELS).part && \
	  $(PY) -m pip wheel --quiet --no-deps --no-cache-dir -w $(LLAMA_WHEELS).part '$(LLAMA)' && mv $(LLAMA_WHEELS).part $(LLAMA_WHEELS); }
	$(PY) -m pip install --quiet --no-deps --force-reinstall $(LLAMA_WHEELS)/*.whl
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -c 'from prompted_explore.guidance.embedded.model import batch_invariant; batch_invariant()'
	rm -f $(VENV)/.installed*
	touch $(STAMP)

# uv prefers the versions already in its output file: a new dependency adds its own pins and moves no other
# (UPGRADE=--upgrade takes the newest versions the ranges admit).
lock: $(STAMP) ## regenerate requirements.lock from pyproject.toml's ranges (uv pip compile), keeping existing pins
	$(PY) -m pip install --quiet uv
	grep -v '^#' $(LOCK) > $(LOCK).pins
	$(VENV)/bin/uv pip compile pyproject.toml --extra dev --python-version 3.11 $(UPGRADE) -o $(LOCK).pins \
	  --python-platform x86_64-manylinux_2_28 --find-links $(TORCH_WHEELS) --no-header --no-annotate --quiet
	{ sed -n '1,/^[^#]/{/^#/p}' $(LOCK); cat $(LOCK).pins; } > $(LOCK).new
	rm $(LOCK).pins; mv $(LOCK).new $(LOCK)

install: $(STAMP) chromium ## create .venv and install the package with its dev extra (and Debian's chromium)

# The dashboard tests and `make screenshot` drive Debian's chromium through playwright (never a
# downloaded browser). Idempotent: nothing happens when it is there; apt-get needs root (CI) or sudo.
chromium: ## install Debian's chromium if it is missing (the dashboard tests, make screenshot)
	@command -v chromium >/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -q && apt-get install -y -q chromium; \
	  elif sudo -n true 2>/dev/null; then sudo apt-get update -q && sudo apt-get install -y -q chromium; \
	  else echo "chromium is missing and apt-get needs root: sudo apt-get install chromium (the dashboard tests need it)"; exit 1; fi; }

train: $(STAMP) ## main job: LLM+SAC+push-first shaping, embedded LLM, quick budget (ARGS="budget=paper seed=1" ...)
	$(PY) -m prompted_explore.train $(ARGS)

sweep: $(STAMP) ## Table I methods x 5 seeds, 2 local jobs (ARGS="budget=paper" ...), one parent MLflow run
	$(PY) -m prompted_explore.train -m sweep=method_seeds hydra/launcher=joblib hydra.launcher.n_jobs=2 $(ARGS)

# The project's store, as conf/logger/mlflow.yaml names it (read, not repeated; evaluated when used), and
# the store a command works on: that SQLite file, or a tracking server (TRACKING_URI=http://127.0.0.1:5000,
# docs/dashboard.md)
DEFAULT_STORE = $(shell $(PY) -m prompted_explore.tracking.mlflow_store)
TRACKING_URI ?= $(DEFAULT_STORE)

# Cluster sweeps (docs/cluster.md): the jobs run on other machines, so they log to an MLflow tracking
# server (TRACKING_URI=http://<host>:<port>), never to the SQLite file of this checkout.
SWEEP ?= method_seeds
define need_server
	@case "$(TRACKING_URI)" in http://*|https://*) ;; *) echo "set TRACKING_URI=http://<mlflow-server>:<port>: the jobs of a cluster sweep log to a tracking server (docs/cluster.md)"; exit 2;; esac
endef

sweep-ray: $(STAMP) ## sweep on an existing Ray cluster: RAY_ADDRESS=<head>:6379 TRACKING_URI=http://<mlflow>:5000 (SWEEP=method_seeds, ARGS=...)
	@test -n "$$RAY_ADDRESS" || { echo "set RAY_ADDRESS=<head-ip>:<port> (what \`ray start --head\` printed; docs/cluster.md)"; exit 2; }
	$(need_server)
	$(PY) -m prompted_explore.train -m sweep=$(SWEEP) hydra/launcher=ray logger.tracking_uri=$(TRACKING_URI) $(ARGS)

sweep-slurm: $(STAMP) ## sweep as SLURM jobs, from the login node: TRACKING_URI=http://<mlflow>:5000 ARGS="hydra.launcher.partition=..." (SWEEP=...)
	$(need_server)
	$(PY) -m prompted_explore.train -m sweep=$(SWEEP) hydra/launcher=slurm logger.tracking_uri=$(TRACKING_URI) $(ARGS)

PROFILE ?= paper
# paper: Table I's 15 runs (add PARTS="table ablation window" for the 50 runs of every part); quick: every part
PARTS ?= $(if $(filter quick,$(PROFILE)),table ablation window,table)
reproduce-table: $(STAMP) ## run the missing runs (PROFILE=paper|quick, PARTS=table ablation window, TRACKING_URI=..., ARGS="--build-only --out DIR"), then Table I, Fig. 3 and the parts' results into experiments/results/$(PROFILE)
	$(PY) -m prompted_explore.campaign.reproduce --profile $(PROFILE) --parts $(PARTS) --tracking-uri '$(TRACKING_URI)' $(ARGS)

table: $(STAMP) ## Table I (mean, 95 % CI, seeds, paper figures) from TRACKING_URI (default: the SQLite store) into outputs/results
	$(PY) -m prompted_explore.analysis.table --tracking-uri '$(TRACKING_URI)' --out outputs/results

OUT ?= outputs/tables
tables: $(STAMP) ## rebuild every results folder's tables and figures from the committed run records into OUT/<folder> (~3 min on 2 busy cores), checked against the committed .md/.csv
	$(PY) -m prompted_explore.campaign.tables --out $(OUT) --check $(ARGS)

record: $(STAMP) ## keep finished runs: their run records into experiments/results/records and one git commit (RUN="<id> ..."; default every FINISHED run of TRACKING_URI)
	$(PY) -m prompted_explore.tracking.run_records export --tracking-uri '$(TRACKING_URI)' --commit $(if $(RUN),--run-id $(RUN))

MLFLOW_PORT ?= 5000
# MLflow's GenAI job runners (eight huey processes) are of no use to this project: off
MLFLOW_ENV := MLFLOW_SERVER_ENABLE_JOB_EXECUTION=false MLFLOW_DISABLE_TELEMETRY=true DO_NOT_TRACK=true
DASHBOARD_LINK = $(PY) -m prompted_explore.analysis.dashboard --store $(STORE) --ui http://127.0.0.1:$(1)
# RECORDS=all (or a folder's records.txt) loads the committed run records into a store of their own, fresh or
# topped up (outputs/records/mlflow.db), and serves that: a fresh clone's dashboard of the paper-scale runs
RECORDS ?=
RECORDS_DB = outputs/records/mlflow.db
UI_STORE = $(if $(RECORDS),sqlite:///$(CURDIR)/$(RECORDS_DB),$(DEFAULT_STORE))
mlflow-ui: $(STAMP) ## serve the project's MLflow store on 127.0.0.1:5000 only; RECORDS=all serves the committed paper-scale runs
	@if [ -n "$(RECORDS)" ]; then mkdir -p $(dir $(RECORDS_DB)) && $(PY) -m prompted_explore.tracking.run_records load \
	  $(if $(filter all,$(RECORDS)),experiments/results/records,$(RECORDS)) --tracking-uri $(UI_STORE); fi
	@$(PY) -m prompted_explore.analysis.dashboard --store $(patsubst sqlite:///%,%,$(UI_STORE)) --ui http://127.0.0.1:5000
	$(MLFLOW_ENV) $(PY) -m mlflow ui --backend-store-uri $(UI_STORE) --host 127.0.0.1 --port 5000

mlflow-server: $(STAMP) ## tracking server for runs on several machines: SQLite store + artifacts served from outputs/artifacts, on 127.0.0.1:5000 (MLFLOW_PORT=...; docs/dashboard.md)
	@echo "runs log to it with logger.tracking_uri=http://127.0.0.1:$(MLFLOW_PORT)"
	@$(call DASHBOARD_LINK,$(MLFLOW_PORT))
	$(MLFLOW_ENV) $(PY) -m mlflow server --backend-store-uri $(DEFAULT_STORE) \
	  --artifacts-destination $(CURDIR)/outputs/artifacts --host 127.0.0.1 --port $(MLFLOW_PORT) --workers 1

STORE ?= $(patsubst sqlite:///%,%,$(DEFAULT_STORE))
screenshot: $(STAMP) chromium ## docs/img/dashboard.png: eval/success_rate of the newest sweep in STORE (a SQLite file), in headless chromium
	$(PY) experiments/dashboard_screenshot.py --store $(STORE) --out docs/img/dashboard.png --runs-out docs/img/dashboard_runs.png

demo: $(STAMP) ## render one heuristic episode (high occlusion) to outputs/demo/episode.gif
	$(PY) -m prompted_explore.demo --occlusion high --seed 0

test: $(STAMP) ## fast test tier (~15 min on 2 quiet cores; 23-31 min beside other jobs)
	$(PY) -m pytest -q -m "not slow"

test-all: $(STAMP) ## every test, slow ones included
	$(PY) -m pytest -q

lint: $(STAMP) ## ruff lint
	$(VENV)/bin/ruff check src tests experiments

PROPOSER ?= heuristic random mixture@0.25 mixture@0.5 mixture@0.75 embedded
eval-proposer: $(STAMP) ## a guide's quality offline (valid / progress / worse share on the fixed 240 decisions) and its expected gain read off the guide-quality curve (PROPOSER="embedded gpt4o_mini ...", API_BASE=http://host:port/v1)
	$(PY) experiments/eval_proposer.py --proposers $(PROPOSER) --scenes decisions --per-level 80 $(if $(API_BASE),--api-base $(API_BASE)) --out outputs/eval_proposer
	$(PY) -m prompted_explore.analysis.place_guide outputs/eval_proposer/summary.csv

bench: $(STAMP) ## benchmarks: environment primitives/s, proposers (latency, validity, one-step outcome)
	$(PY) experiments/bench_env.py
	$(PY) experiments/eval_proposer.py --proposers random heuristic embedded --per-level 20

eval-scenes: $(STAMP) ## run the heuristic and random policies over the shipped scene set
	$(PY) -m prompted_explore.evaluation.scenes --scenes experiments/scenes --policy heuristic
	$(PY) -m prompted_explore.evaluation.scenes --scenes experiments/scenes --policy random

scenes: $(STAMP) ## regenerate experiments/scenes (tuned set) and experiments/scenes_heldout (the confirmation's) from their seeds
	$(PY) experiments/make_scenes.py
	$(PY) experiments/make_scenes.py --seed 77031 --out experiments/scenes_heldout

clean: ## remove the venv and outputs
	rm -rf $(VENV) outputs .pytest_cache .ruff_cache
