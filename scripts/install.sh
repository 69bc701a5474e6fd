#!/usr/bin/env bash
# Install semplan and its tools into .venv (offline models ship in the repo).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
. .venv/bin/activate
python -m pip install --quiet --upgrade pip
# torch first, pinned: the CPU build; an open requirement would pull a CUDA build.
python -m pip install --quiet torch==2.13.0
python -m pip install --quiet -e ".[dev,bench]"
