#!/bin/sh
# The campaign's frozen decks and plugin under results/campaign/, made from
# git (README.md of this folder says which commit each comes from), and the
# finished runs kept in doc/validation/runs/ (harvest.py); what is there
# already is kept. Needs main's build/ (for the LAMMPS it points to).
#   sh doc/validation/campaign/SETUP.sh
set -e
C=results/campaign
mkdir -p $C
if [ ! -d $C/chute-90f630b ]; then
  git archive 90f630b examples/chute | tar -x --strip-components=2 -C $C --one-top-level=chute-90f630b
fi
# amendment B5: in.prepare of 76596ce (N_r = 600 prepares)
if [ ! -d $C/chute-90f630b-prep76596ce ]; then
  cp -a $C/chute-90f630b $C/chute-90f630b-prep76596ce.tmp
  git show 76596ce:examples/chute/in.prepare > $C/chute-90f630b-prep76596ce.tmp/in.prepare
  mv $C/chute-90f630b-prep76596ce.tmp $C/chute-90f630b-prep76596ce
fi
# amendment D1: the rain zone's drag of 1d48c21
if [ ! -d $C/chute-90f630b-prep76596ce-rainD ]; then
  cp -a $C/chute-90f630b-prep76596ce $C/chute-90f630b-prep76596ce-rainD.tmp
  git show 1d48c21:examples/chute/in.chute.common > $C/chute-90f630b-prep76596ce-rainD.tmp/in.chute.common
  mv $C/chute-90f630b-prep76596ce-rainD.tmp $C/chute-90f630b-prep76596ce-rainD
fi
# the plugin as of 30a9684, against the LAMMPS that main's build/ uses (no rebuild of LAMMPS)
if [ ! -f $C/granlubeplugin-30a9684.so ]; then
  src=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' build/CMakeCache.txt)
  bin=$(sed -n 's/^LAMMPS_BINARY_DIR:PATH=//p' build/CMakeCache.txt)
  if [ -z "$src" ] || [ -z "$bin" ]; then echo "SETUP: configure main's build/ first"; exit 1; fi
  w=$(mktemp -d)
  git archive 30a9684 | tar -x -C $w
  cmake -S $w -B $w/build -DCMAKE_BUILD_TYPE=Release -DGRANLUBE_TESTS=OFF -DGRANLUBE_BENCHMARKS=OFF \
        -DLAMMPS_SOURCE_DIR=$src -DLAMMPS_BINARY_DIR=$bin > $w/configure.log
  cmake --build $w/build --target granlubeplugin -j2 > $w/build.log
  cp $w/build/granlubeplugin.so $C/granlubeplugin-30a9684.so.tmp
  mv $C/granlubeplugin-30a9684.so.tmp $C/granlubeplugin-30a9684.so
  rm -rf $w
fi
# amendment G4: the finished runs kept in git, where this machine has none of its own
/usr/bin/python3 doc/validation/campaign/harvest.py --restore --campaign $C
# RESUME_SWEEP_E waits for this
date > $C/SETUP.done
echo "SETUP: $C has the frozen decks and granlubeplugin-30a9684.so"
