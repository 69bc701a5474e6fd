#!/usr/bin/env bash
# The whole test suite, headless: pybullet DIRECT, Textual run_test, rerun to files.
set -euo pipefail
cd "$(dirname "$0")/.."
export RERUN_ANALYTICS_DIR="${RERUN_ANALYTICS_DIR:-$(mktemp -d)}"
exec .venv/bin/python -m pytest "$@"
