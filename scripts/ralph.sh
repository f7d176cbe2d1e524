#!/usr/bin/env bash
# Ralph, a real xAPI Learning Record Store, for the LMS tests and its faults.
#   scripts/ralph.sh install          create the venv (artifacts/ralph-venv, git-ignored) if missing
#   scripts/ralph.sh start DIR PORT   start on 127.0.0.1:PORT, statements and auth under DIR;
#                                     waits until /whoami answers, prints the pid
#   scripts/ralph.sh stop DIR         stop the server started for DIR
# Runs Ralph's app with uvicorn through scripts/ralph_app.py (a workaround for the fs backend).
# Credentials: user "meniscus", password "meniscus-test" (test-only, written to DIR/auth.json).
set -euo pipefail
cd "$(dirname "$0")/.."

RALPH_VERSION=5.1.0
VENV=${RALPH_VENV:-$PWD/artifacts/ralph-venv}
RALPH_USER=meniscus
RALPH_PASS=meniscus-test

install() {
  if [ -x "$VENV/bin/ralph" ] && "$VENV/bin/python" -c "import requests" 2>/dev/null; then return 0; fi
  mkdir -p "$(dirname "$VENV")"
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check "ralph-malph[cli,lrs]==$RALPH_VERSION" requests
}

start() {
  local dir=$1 port=$2
  install
  mkdir -p "$dir/data"
  export RALPH_APP_DIR="$dir" RALPH_AUTH_FILE="$dir/auth.json" RALPH_RUNSERVER_BACKEND=fs
  if [ ! -s "$dir/auth.json" ]; then
    "$VENV/bin/ralph" auth -u "$RALPH_USER" -p "$RALPH_PASS" -s all -M "mailto:lrs-admin@example.com" -w >/dev/null
  fi
  export RALPH_BACKENDS__LRS__FS__DEFAULT_DIRECTORY_PATH="$dir/data"
  # Ralph's app under uvicorn directly (one process, no reloader), with the fs backend's
  # writes made appends: scripts/ralph_app.py explains the workaround.
  local app_dir=$PWD/scripts
  (cd "$dir" && exec "$VENV/bin/python" -m uvicorn ralph_app:app --app-dir "$app_dir" --host 127.0.0.1 --port "$port" >"$dir/ralph.log" 2>&1) &
  local pid=$!
  echo "$pid" >"$dir/ralph.pid"
  for _ in $(seq 1 150); do
    if "$VENV/bin/python" - "$port" <<'PY' 2>/dev/null
import sys, urllib.request
urllib.request.urlopen(f"http://127.0.0.1:{sys.argv[1]}/__heartbeat__", timeout=1)
PY
    then
      echo "$pid"
      return 0
    fi
    if ! kill -0 "$pid" 2>/dev/null; then
      echo "ralph exited; log:" >&2
      cat "$dir/ralph.log" >&2
      return 1
    fi
    sleep 0.2
  done
  echo "ralph did not answer on port $port within 30 s; log:" >&2
  cat "$dir/ralph.log" >&2
  return 1
}

stop() {
  local dir=$1
  [ -f "$dir/ralph.pid" ] || return 0
  local pid
  pid=$(cat "$dir/ralph.pid")
  # uvicorn runs in the ralph process itself; stop it and wait for the port to close
  kill "$pid" 2>/dev/null || true
  for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
  rm -f "$dir/ralph.pid"
}

case "${1:-}" in
  install) install ;;
  start) start "$2" "$3" ;;
  stop) stop "$2" ;;
  *) echo "usage: $0 install | start DIR PORT | stop DIR" >&2; exit 2 ;;
esac
