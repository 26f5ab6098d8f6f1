#!/bin/sh
# install_tools.sh DIR: `npm ci` in DIR (package.json, package-lock.json copied there by CMake),
# unless DIR/node_modules already holds what this very lockfile pins. Exit 77 (ctest: skipped)
# when node or npm cannot run; any other failure fails.
set -e
dir=$1
cd "$dir"
if ! node --version >/dev/null 2>&1 || ! npm --version >/dev/null 2>&1; then
  echo "node or npm cannot run here (Debian: nodejs, npm); the glTF Validator is not installed" >&2
  exit 77
fi
if [ -f node_modules/.installed-lock.json ] && cmp -s package-lock.json node_modules/.installed-lock.json; then
  echo "test tools already installed in $dir/node_modules"
  exit 0
fi
npm ci --no-audit --no-fund --loglevel=error
cp package-lock.json node_modules/.installed-lock.json
node -e "console.log('gltf-validator ' + require('gltf-validator').version() + ' installed in $dir')"
