#!/usr/bin/env bash
# Manual check of the viewer on a virtual display: starts Xvfb, opens `qualmdp view` on a run
# folder, waits for the figures to load, points the mouse at the area (hover line), takes a
# screenshot and stops both. Needs Xvfb (apt-get install -y xvfb); not used by the tests or CI.
# Usage: scripts/view-under-xvfb.sh RUN_DIR [OUT.png] [WAIT_SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
RUN_DIR=${1:?usage: scripts/view-under-xvfb.sh RUN_DIR [OUT.png] [WAIT_SECONDS]}
OUT=${2:-/tmp/qualmdp-view.png}
WAIT=${3:-15}
JAR=target/qualmdp.jar
[ -f "$JAR" ] || { echo "build first: mvn -B -o -q package -DskipTests" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "Xvfb not installed (apt-get install -y xvfb)" >&2; exit 2; }
DISP=:${XVFB_DISPLAY:-97}
Xvfb "$DISP" -screen 0 1280x1000x24 -nolisten tcp >/dev/null 2>&1 &
XPID=$!
VPID=
cleanup() {
    [ -n "$VPID" ] && kill "$VPID" 2>/dev/null || true
    kill "$XPID" 2>/dev/null || true
}
trap cleanup EXIT
sleep 1.5
DISPLAY=$DISP java -jar "$JAR" view "$RUN_DIR" &
VPID=$!
sleep "$WAIT"
# the window is centred on the 1280x1000 screen; (560, 420) lies over the area plot
DISPLAY=$DISP java -cp "$JAR" scripts/Screenshot.java "$OUT" 560 420
