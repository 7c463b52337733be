#!/usr/bin/env bash
# Set up (a venv in .venv with the pinned dependencies) and run the simulated handover demo.
# Extra arguments go to `letgo demo`, e.g. `bash scripts/demo.sh --video`.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install -q --disable-pip-version-check -e .
.venv/bin/letgo demo "$@"
