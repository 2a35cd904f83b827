#!/usr/bin/env bash
# Films the demo session with the lab's front and side cameras (inertialab-cli render-video).
# VTK draws through X here, so without a display the render runs under xvfb-run.
# Usage: render-demo-videos.sh CLI SESSION [render-video options...]
set -euo pipefail
cli=$1
shift
# Mesa's llvmpipe is unloaded at exit, so LeakSanitizer (asan preset) would report its
# allocations under a module no suppression can name; address and UB checks stay on.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
if [[ -n "${DISPLAY:-}" ]]; then
  exec "$cli" render-video "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$cli" render-video "$@"
