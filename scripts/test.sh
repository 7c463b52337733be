#!/usr/bin/env bash
# Set up (a venv in .venv with the pinned dependencies) and run letgo's checks and tests.
# Extra arguments go to pytest, e.g. `bash scripts/test.sh -k biotac`.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
# With the ray extra: the tests run campaigns on a local Ray instance too (--backend ray).
.venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test,ray]'
# ROS 1 for the node's tests (Debian packages, .venv-ros); LETGO_NO_ROS=1 skips them. In CI
# a failure here fails the run: a silently skipped ROS test would hide a broken install.
if [ "${LETGO_NO_ROS:-0}" != 1 ]; then
    if ! bash scripts/setup-ros1.sh; then
        [ "${CI:-}" = true ] && exit 1
        echo "warning: no ROS 1 here, its tests will skip" >&2
    fi
fi
.venv/bin/ruff check src tests tools
.venv/bin/ruff format --check src tests tools
.venv/bin/python -m pytest -q "$@"
