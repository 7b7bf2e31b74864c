#!/usr/bin/env bash
# Renders every docs/lighting/*.json scene to the PNG beside it (320x240).
set -euo pipefail
cd "$(dirname "$0")"
for scene in *.json; do
  lighting-explorer render "$scene" --out "${scene%.json}.png"
done
