#!/usr/bin/env bash
# Runs paraview_series_test.py under ParaView's pvpython on a virtual X display (Debian's ParaView
# renders through GLX only). Xvfb sometimes is not yet accepting connections when pvpython starts
# on a loaded machine ("bad X server connection"): pvpython waits (up to 20 s) until the display
# opens, and a start that still meets a dead server is retried; nothing else is.
set -uo pipefail
here=$(dirname "$0")
for tool in pvpython xvfb-run; do
  command -v $tool > /dev/null || { echo "SKIP: $tool not installed (apt-get install paraview python3-paraview xvfb xauth)"; exit 77; }
done
# Inside xvfb-run: wait until XOpenDisplay succeeds (libX11 comes with ParaView), then pvpython.
wait_then_run='for i in $(seq 100); do
  /usr/bin/python3 -c "import ctypes, sys; x = ctypes.CDLL(\"libX11.so.6\"); x.XOpenDisplay.restype = ctypes.c_void_p; sys.exit(0 if x.XOpenDisplay(None) else 1)" && break
  sleep 0.2
done
exec pvpython "$@"'
for try in 1 2 3; do
  log=$(xvfb-run -a -s "-screen 0 640x480x24" bash -c "$wait_then_run" _ "$here/paraview_series_test.py" "$@" 2>&1)
  rc=$?
  if [ $rc -eq 0 ] || ! grep -q "bad X server connection" <<< "$log"; then
    printf '%s\n' "$log" | head -40
    exit $rc
  fi
  echo "try $try: Xvfb was not ready, starting it again"
done
printf '%s\n' "$log" | head -40
exit 1
