#!/usr/bin/env bash
# The main command of README.md: installs what is missing, builds, and reproduces the paper's
# orbit change (Xu & Huo 2014, Sec. 4): out/paper_orbit_change/{timeseries.csv, summary.json,
# fig2.png, fig2.svg, fig2.pdf, video.mp4}. Extra arguments go to `stratosat run`.
set -euo pipefail
cd "$(dirname "$0")"
bash tools/setup.sh
out=out/paper_orbit_change
# --overwrite: a rerun replaces the results of the last one (a failed rerun keeps them and writes
# timeseries.partial.csv and summary.partial.json beside them)
./build/stratosat run scenarios/paper_orbit_change.toml --out "$out" --overwrite "$@"
/usr/bin/python3 tools/plot_fig2.py "$out/timeseries.csv" --out "$out"
./build/stratosat render scenarios/paper_orbit_change.toml --out "$out/video.mp4"
echo "outputs in $out/"
