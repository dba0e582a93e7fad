#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job. Results go to out/main/.
# Until the experiment programs exist, the main job validates and summarises the bundled models.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh opt
mkdir -p out/main
./build/opt/tiplab check models/*.yaml | tee out/main/models.txt
