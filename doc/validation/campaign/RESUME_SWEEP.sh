#!/bin/sh
# The S = 10 sweep (doc/validation.md: sweep rules, amendment B2) at the
# scan's choice (doc/validation/scan_S10/regime_map.md): R3 C = 2e4 with
# tangential_reduce yes, R4 coulomb strict; seed 7241. Rerun to resume.
# Its first runs were lost with the machine in the ninth session (amendment
# G): it runs again from nothing, every point with D1's decks (90f630b with
# in.prepare of 76596ce and in.chute.common of 1d48c21) and the plugin of 30a9684.
set -e
C=results/campaign
sh doc/validation/campaign/SETUP.sh
shared="--set tangential_reduce=yes --set coulomb=strict --set seed=7241
  --plugin $PWD/$C/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr"
common="--set C=2e4 $shared"
# the points whose first run has not finished (N_r = 0, 20, 100, 300, 600, dry 100, 300, 600
# at first; G4: a run restored from git is finished, and the frozen sweep.py would prepare it
# again), the cheapest first, one at a time (G5: on a machine that may not outlive the session,
# the points that fit in one); once every point has its first run, the sweep call would refuse
# the reruns' directories
last=
while points=$(/usr/bin/python3 doc/validation/campaign/b1_sweep.py --next); do
  if [ "$points" = "$last" ]; then echo "RESUME_SWEEP: $points did not finish"; exit 1; fi
  last=$points
  nice -n 10 /usr/bin/python3 $C/chute-90f630b-prep76596ce-rainD/sweep.py --preset validation --parallel 1 --np 1 \
    $points --out $C/sweep --set min_blocks=40 --set max_blocks=120 $common
done
# amendment B2's reruns of unbalanced points, from where their production began (B4); the lock
# waits for RESUME_SWEEP_E if it runs one of them (G7)
flock $C/b1_sweep.lock /usr/bin/python3 doc/validation/campaign/b1_sweep.py $common
# amendment H3: then the reruns of amendment E's points that can run now (its N_r = 300's,
# while RESUME_SWEEP_E runs its N_r = 600); exit 1 at E's first point not finished
flock $C/b1_sweepC4e4.lock /usr/bin/python3 doc/validation/campaign/b1_sweep.py --sweep sweepC4e4 \
  --set C=4e4 $shared || true
# the verdicts of main's aggregate.py (amendment A1) and the findings of the sweep rules,
# with the realization spreads of amendments B6b and C (doc/validation/campaign/ensemble.py)
/usr/bin/python3 examples/chute/sweep.py --collect --out $C/sweep --Nr 0 20 100 300 600 --Nr-dry 100 300 600 \
  --spread Qflux_mix=0.185 --spread h=0.026 \
  --spread u_mix=0.106 --spread u_bulk=0.106 --spread dv_bulk=0.168 --spread n_pp=0.266 --spread Z_p=0.279
