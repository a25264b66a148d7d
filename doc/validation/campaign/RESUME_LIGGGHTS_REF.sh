#!/bin/sh
# The coulomb liggghts references of the scan (N_r = 0 and dry N_r = 100), which
# do not depend on R3's choice, ahead of RESUME_LIGGGHTS: the same sweep.py calls
# that its regime_scan.py makes, so that it finds them done. Rerun to resume.
set -e
C=results/campaign
for nr in 0.0 100.0; do
  p=Nr$(echo $nr | sed 's/\.0$//')_C0_trno_liggghts
  cmd="/usr/bin/python3 $PWD/$C/chute-90f630b/sweep.py --preset validation --np 1 --Nr $nr --cohesion 0 --out $C/scan/$p --set tangential_reduce=no --set coulomb=liggghts --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr --set min_blocks=40"
  echo "# $cmd" >> $C/scan/$p.log
  nice -n 10 $cmd >> $C/scan/$p.log 2>&1
done
