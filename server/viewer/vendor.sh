#!/usr/bin/env bash
# Rebuild static/vendor/ from the versions pinned in package-lock.json (run by `make viewer-vendor`):
# one ES module bundle of three.js (+ OrbitControls) and @msgpack/msgpack, their licences and versions.
# The result is committed, so the server needs neither npm nor a CDN at run time.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
out=static/vendor
mkdir -p "$out"
npx esbuild vendor-entry.js --bundle --format=esm --minify --legal-comments=none --target=es2020 \
  --outfile="$out/vendor.js"
cp node_modules/three/LICENSE "$out/LICENSE.three.txt"
cp node_modules/@msgpack/msgpack/LICENSE "$out/LICENSE.msgpack.txt"
{
  echo "vendor.js bundles these npm packages (versions pinned in package-lock.json), built with esbuild:"
  for p in three @msgpack/msgpack esbuild; do
    echo "$p $(node -p "require('./node_modules/$p/package.json').version")"
  done
} > "$out/VERSIONS.txt"
echo "wrote $out/vendor.js ($(wc -c < "$out/vendor.js") bytes)"
