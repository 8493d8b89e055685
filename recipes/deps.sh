#!/bin/sh
# Install the Debian 12 packages this project needs, if any is missing.
# Run as root on a fresh machine; a no-op (one dpkg query) when all are there.
set -e
PKGS="make gcc libc6-dev pkg-config libgsl-dev libhdf5-dev hdf5-tools libqhull-dev gnuplot-nox valgrind"
# movies (make movie, make videoS1..S4: recipes/video.mk)
PKGS="$PKGS ffmpeg"
# Python access and the tests that open our files with other tools'
# readers: examples/read_trajectory.py (numpy + h5py), vmanalyze vtk (VTK)
PKGS="$PKGS python3 python3-numpy python3-h5py python3-vtk9"
# make check-slurm: a one-node SLURM cluster (tests/slurm.sh)
PKGS="$PKGS slurm-wlm munge"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
    echo "deps: installing$missing" >&2
    if [ "$(id -u)" != 0 ]; then
        echo "deps: missing packages and not root; run as root: apt-get install$missing" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi
