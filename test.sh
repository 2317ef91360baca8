#!/usr/bin/env bash
# agglo test suite: set-up (idempotent, no main job), the C++ style-header
# check (ctest), then pytest (unit tests and short LIGGGHTS / YADE runs).
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh --no-run
echo "== ctest"
(cd build && ctest --output-on-failure)
echo "== pytest"
exec .venv/bin/python -m pytest "$@"
