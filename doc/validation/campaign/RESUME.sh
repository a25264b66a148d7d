#!/bin/sh
# The S = 10 regime scan under amendment A (doc/validation.md): min_blocks 40.
# Run from the repository root; rerun the same script after a kill to resume.
set -e
scan="nice -n 10 /usr/bin/python3 results/campaign/chute-90f630b/regime_scan.py --parallel 2 --out results/campaign/scan --plugin $PWD/results/campaign/granlubeplugin-30a9684.so --lmp $PWD/build/lmp --table $PWD/potentials/paper_table2.sjkr --set min_blocks=40"
$scan --C 4e4 8e4 --tangential-reduce no
$scan --C 2e4 4e4 8e4 --tangential-reduce yes
