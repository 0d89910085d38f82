#!/usr/bin/env bash
# Installs the non-Python tools the tests use (npm gltf-validator). Idempotent.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ -f "$here/package.json" ] && [ ! -d "$here/node_modules/gltf-validator" ]; then
  (cd "$here" && npm ci --silent --no-audit --no-fund)
fi
