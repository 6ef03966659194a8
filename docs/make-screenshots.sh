#!/usr/bin/env bash
# Makes the README's pictures (docs/images/) from the bundled demo trajectory, so that they can
# be made again after the views change: the 3D view with tendency ellipsoids and flow-group
# arrows (`coalesce render`), the evolution diagram (`coalesce diagram`), the whole workbench
# with a track selected in every view (the LinkedDiagramTest GUI test keeps its window), the
# geometric and distance runs' diagrams stacked, the second aligned to the first (the
# DiagramStackTest GUI test keeps its dock), and the observables plots of the two criteria
# compared (the ObservablesDockTest GUI test keeps its panel).
# Needs a build (BUILD, default build/) and xvfb-run. Usage: bash docs/make-screenshots.sh
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
coalesce=$build/app/coalesce
out=$root/docs/images
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
screen=(-a -s "-screen 0 1600x1200x24")

mkdir -p "$out" "$scratch/shots"
"$coalesce" analyze "$root/resources/demo/traj.dump.gz" --criterion geometric:cutoff=1.5,name=tw \
    --out "$scratch/runs" --tables results --session "$scratch/demo.coalesce-session" >/dev/null
# The glyphs alone: the session's vapour hidden (a session field the command line does not set).
sed 's/"vapour": "show"/"vapour": "hide"/' "$scratch/demo.coalesce-session" \
    >"$scratch/glyphs.coalesce-session"
xvfb-run "${screen[@]}" "$coalesce" render "$scratch/glyphs.coalesce-session" --frame 70 \
    --size 1200x800 --cluster-ellipsoids --tendency --flow-arrows \
    --out "$out/tendency-ellipsoids.png"
"$coalesce" diagram "$scratch/demo.coalesce-session" --size 1600x900 \
    --out "$out/evolution-diagram.png"
COALESCE_SCREENSHOT_DIR="$scratch/shots" xvfb-run "${screen[@]}" "$build/tests/LinkedDiagramTest" \
    >/dev/null
cp "$scratch/shots/linked-diagram-track.png" "$out/workbench.png"
COALESCE_SCREENSHOT_DIR="$scratch/shots" xvfb-run "${screen[@]}" "$build/tests/DiagramStackTest" \
    >/dev/null
cp "$scratch/shots/stacked-diagrams.png" "$out/stacked-diagrams.png"
COALESCE_SCREENSHOT_DIR="$scratch/shots" xvfb-run "${screen[@]}" "$build/tests/ObservablesDockTest" \
    >/dev/null
cp "$scratch/shots/observables-dock-panel.png" "$out/observables.png"
echo "made: $out/tendency-ellipsoids.png $out/evolution-diagram.png $out/workbench.png" \
    "$out/stacked-diagrams.png $out/observables.png"
