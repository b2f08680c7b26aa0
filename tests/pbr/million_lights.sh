#!/bin/sh
# million_lights.sh CHAPTER SCENE_OUT [flags...]: writes a scene of a million point lights (35 MB,
# so made here rather than committed) and runs CHAPTER on it with the flags; the test expects the
# one-line error that names the limit.
set -e
chapter=$1 scene=$2
shift 2
awk 'BEGIN {
    printf "{\"camera\":{\"position\":[0,0,5],\"target\":[0,0,0]},\"objects\":[{\"shape\":\"sphere\"}],\"lights\":["
    for (i = 0; i < 1000000; ++i) printf "%s{\"type\":\"point\",\"position\":[0,0,2]}", (i ? "," : "")
    print "]}"
}' >"$scene"
exec "$chapter" --scene "$scene" "$@"
