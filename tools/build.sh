#!/usr/bin/env bash
# Installs the Debian packages if missing, then configures and builds the Release preset.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
