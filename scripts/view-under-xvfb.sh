#!/usr/bin/env bash
# Manual check of the viewer on a virtual display: starts Xvfb, opens `qualmdp view` on a run
# folder, waits for the figures to load, points the mouse at the area (hover line), takes a
# screenshot and stops both. Needs Xvfb (apt-get install -y xvfb); not used by the tests or CI.
# Paths are taken where the script is called. Exits non-zero, leaving no PNG, when the viewer
# exits early or the screen it shows is blank.
# Usage: scripts/view-under-xvfb.sh RUN_DIR [OUT.png] [WAIT_SECONDS]
set -euo pipefail
usage="usage: scripts/view-under-xvfb.sh RUN_DIR [OUT.png] [WAIT_SECONDS]"
RUN_DIR=${1:?$usage}
OUT=${2:-qualmdp-view.png}
WAIT=${3:-15}
HERE=$(cd "$(dirname "$0")/.." && pwd)
JAR=${QUALMDP_JAR:-$HERE/target/qualmdp.jar}
[ -f "$JAR" ] || { echo "build first: mvn -B -q package -DskipTests (no $JAR)" >&2; exit 2; }
[ -d "$RUN_DIR" ] || { echo "$RUN_DIR: no such folder" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "Xvfb not installed (apt-get install -y xvfb)" >&2; exit 2; }
RUN_DIR=$(cd "$RUN_DIR" && pwd)
case "$OUT" in /*) ;; *) OUT="$PWD/$OUT" ;; esac
rm -f "$OUT"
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
kill -0 "$XPID" 2>/dev/null || { echo "Xvfb did not start on $DISP" >&2; exit 1; }
DISPLAY=$DISP java -jar "$JAR" view "$RUN_DIR" &
VPID=$!
sleep "$WAIT"
if ! kill -0 "$VPID" 2>/dev/null; then
    set +e
    wait "$VPID"
    code=$?
    echo "the viewer exited early (status $code); no screenshot" >&2
    exit $(( code == 0 ? 1 : code ))
fi
# the window is centred on the 1280x1000 screen; (560, 420) lies over the area plot
DISPLAY=$DISP java -cp "$JAR" "$HERE/scripts/Screenshot.java" "$OUT" 560 420
