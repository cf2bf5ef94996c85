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

# Installs what is missing, lays out the workspace and builds incrementally (-j2).
rf_build() {
  "$RF_ROOT/scripts/install-deps"
  mkdir -p "$RF_WS/src"
  ln -sfn "$RF_ROOT" "$RF_WS/src/reliability_fusion"
  (cd "$RF_WS" && catkin_make -j2 "${rf_catkin_args[@]}" "$@")
}

rf_source() {
  set +u
  # shellcheck disable=SC1091
  source "$RF_WS/devel/setup.bash"
  set -u 2>/dev/null || true
}
