#!/bin/bash
# roslaunch env-loader for a computer that runs part of bala (bala.launch's perception_machine):
# sets up this checkout's ROS environment, then runs the node roslaunch asked for.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:$PATH"   # Debian's python3 (with rospy and torch), not a pyenv one
# shellcheck disable=SC1091
source "$here/devel/setup.bash"
exec "$@"
