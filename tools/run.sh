#!/usr/bin/env bash
# Builds spall and runs the default scene: a small nanoindentation of a porous YSZ block, with
# Oliver-Pharr E and H printed at the end. Extra arguments go to spall-nanoindent
# (e.g. --preset thesis, --set indenter_load.p_max=3e-3, --threads 1). It replaces its own
# earlier result in out/nanoindentation (--overwrite).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh >/dev/null
exec build/release/scenes/spall-nanoindent --overwrite "$@"
