#!/usr/bin/env bash
# Regenerates the key table at the end of scenarios/README.md from `stylet schema` (a test checks they match).
set -euo pipefail
cd "$(dirname "$0")/.."
readme=scenarios/README.md
marker='| key | type | unit | default | meaning |'
head_part=$(awk -v m="$marker" 'index($0, m) == 1 { exit } { print }' "$readme")
{ printf '%s\n\n' "$head_part"; build/bin/stylet schema; } > "$readme.tmp"
mv "$readme.tmp" "$readme"
