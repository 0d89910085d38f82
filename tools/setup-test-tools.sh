#!/usr/bin/env bash
# Installs the non-Python tools the tests use (npm gltf-validator, pinned in package-lock.json).
# Idempotent: does nothing when tools/node_modules already holds the validator.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ -f "$here/package.json" ] && [ ! -d "$here/node_modules/gltf-validator" ]; then
  if ! command -v npm >/dev/null 2>&1; then
    echo "setup-test-tools: npm not found; install Node.js 18+ to run the glTF validator tests" >&2
    exit 1
  fi
  (cd "$here" && npm ci --silent --no-audit --no-fund)
fi
