#!/usr/bin/env bash
# Installs what is missing, builds, and runs every paper scenario into results/paper/ (a folder per scenario
# with log.csv, summary.json, scenario.resolved.yaml and plots), printing the table against the paper.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh
build/bin/stylet run scenarios/paper/*.yaml --out results/paper
