#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: dependencies, build, ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
ctest --preset release "$@"
