#!/usr/bin/env bash
# Fails when a tracked C or C++ file differs from clang-format's output (.clang-format); fix with
#   git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | xargs clang-format --dry-run --Werror
echo "format: every C and C++ file is clang-formatted"
