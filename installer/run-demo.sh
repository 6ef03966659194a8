#!/usr/bin/env bash
# README command 1: install dependencies, build, open the app on the bundled demo data.
# With --headless IMAGE it opens no window and draws the demo's first frame into IMAGE
# instead (no display needed): how installer/check-fresh-debian12.sh proves command 1.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
demo="$root/resources/demo/traj.dump.gz"
if [ "${1:-}" = --headless ] && [ -z "${2:-}" ]; then
    echo "usage: run-demo.sh [--headless IMAGE]" >&2
    exit 2
fi
bash "$root/installer/install-deps.sh"
bash "$root/installer/build.sh"
if [ "${1:-}" = --headless ]; then
    exec "$root/build/app/coalesce" render "$demo" --frame 0 --size 1024x768 --out "$2"
fi
exec "$root/build/app/coalesce" "$demo"
