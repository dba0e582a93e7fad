#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the test suite.
#   scripts/test.sh          all tests (quick and full tiers)
#   scripts/test.sh --quick  the quick tier only (label "quick", about a minute)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh opt
jobs="$(nproc 2>/dev/null || echo 2)"
if [ "${1:-}" = "--quick" ]; then
  ctest --preset quick -j "$jobs"
else
  ctest --preset opt -j "$jobs"
fi
