#!/usr/bin/env bash
# Runs a command with an X display: the current one if $DISPLAY is set,
# otherwise a private Xvfb (Mesa llvmpipe) started by xvfb-run.
set -euo pipefail
export QT_XCB_GL_INTEGRATION=${QT_XCB_GL_INTEGRATION:-xcb_glx}
export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
if [[ -n "${DISPLAY:-}" ]]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"
