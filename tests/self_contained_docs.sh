#!/usr/bin/env bash
# The repository documents its own physics (docs/model.md): no file may send readers outside it
# (the developers' shared contract and design notes are not part of a clone).
# Usage: self_contained_docs.sh <source dir>
set -u
cd "$1" || exit 1
# The pattern is written with brackets so that this file does not match it itself.
hits=$(grep -rn -I -E '[.][.]/shared|MODEL[.]md|DESIGN[.]md|MODEL[ ]§' . \
  --exclude-dir=.git --exclude-dir='build*' --exclude-dir='out*' --exclude-dir=.cache)
if [ -n "$hits" ]; then
  echo "references outside the repository (cite docs/model.md sections instead):"
  echo "$hits"
  exit 1
fi
echo "no references outside the repository"
