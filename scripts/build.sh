#!/usr/bin/env bash
# Configures and builds one preset (default: opt). Usage: scripts/build.sh [opt|debug|asan]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-opt}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
