# Shared by the project's scripts: workspace location, the Python/ROS environment, the build.
# Source it; do not run it.
RF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RF_WS="${RF_WORKSPACE:-$RF_ROOT/.ws}"
# ROS tools must run on Debian's interpreter, not a python3 that happens to be first on the PATH.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
export ROS_HOME="$RF_WS/ros_home"
export ROS_LOG_DIR="$RF_WS/ros_home/log"
export ROSCONSOLE_STDOUT_LINE_BUFFERED=1
export PYTHONDONTWRITEBYTECODE=1
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$RF_WS/xdg}"
mkdir -p "$ROS_LOG_DIR" "$XDG_RUNTIME_DIR" 2>/dev/null && chmod 700 "$XDG_RUNTIME_DIR" 2>/dev/null || true

rf_catkin_args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
                -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON)

rf_source() {
  set +u
  # shellcheck disable=SC1091
  source "$RF_WS/devel/setup.bash"
  set -u 2>/dev/null || true
}

# --help or -h among the arguments: prints the script's header comment (the comment lines after the
# shebang) and exits 0.
rf_help() {
  local script="$1"
  shift
  local a
  for a in "$@"; do
    if [ "$a" = "--help" ] || [ "$a" = "-h" ]; then
      awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$script"
      exit 0
    fi
  done
}

# rf_logged NAME LOG MESSAGE COMMAND...: prints "NAME: MESSAGE", runs COMMAND with its output in LOG,
# says every 30 s that it is still at work (with catkin's percentage when the log has one), and on
# failure prints the last 30 lines and where the whole log is. Returns COMMAND's status.
rf_logged() {
  local name="$1" log="$2" message="$3"
  shift 3
  echo "$name: $message"
  local start=$SECONDS next=30 pct
  "$@" > "$log" 2>&1 &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    sleep 1
    if [ $((SECONDS - start)) -ge "$next" ]; then
      pct=$(grep -oE '^\[ *[0-9]+%\]' "$log" 2>/dev/null | tail -1 | tr -d '[] ' || true)
      echo "$name: ... still at work, ${pct:+$pct, }$((SECONDS - start)) s"
      next=$((next + 30))
    fi
  done
  if wait "$pid"; then
    return 0
  fi
  tail -30 "$log" >&2
  echo "$name: failed after $((SECONDS - start)) s; the whole log: $log" >&2
  return 1
}

# Lays out the workspace and builds incrementally (-j2), without installing anything. The build
# runs without the variables a sourced devel space sets: catkin snapshots the environment at
# configure time, and a snapshot taken inside a sourced workspace would be empty.
rf_catkin() {
  mkdir -p "$RF_WS/src"
  ln -sfn "$RF_ROOT" "$RF_WS/src/reliability_fusion"
  (cd "$RF_WS" && env -u ROS_PACKAGE_PATH -u CMAKE_PREFIX_PATH -u LD_LIBRARY_PATH -u PKG_CONFIG_PATH \
     -u PYTHONPATH -u ROSLISP_PACKAGE_DIRECTORIES -u ROS_ROOT -u ROS_ETC_DIR -u ROS_DISTRO \
     catkin_make -j2 "${rf_catkin_args[@]}" "$@")
}
