#!/usr/bin/env bash
# Run a command with DISPLAY set: an existing display is used as is, otherwise one Xvfb is
# started for the whole command (one server, rather than one per test: X connections in some
# sandboxes fail now and then, and fewer connections fail less often).
set -euo pipefail
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
