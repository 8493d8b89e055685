#!/bin/bash
# recipes/figS3.awk against hand-made inputs whose answers are known:
#   the state rule (a run below the k_T1 cut is not plastic, so its activity
#   leaves the <v>-against-n count), strict rises and rises beyond the
#   standard errors, l_Q with "no zero crossing" counted as the longest, the
#   far tail of C_Q, gamma_c, gamma_half and the ratio of the G0 over the
#   rigid soft-solid activities only, a run's live cells, and runs not made
#   or failed.
# Prints "PASS: figS3_awk.sh:name" / "FAIL: ..." lines.
set -u
cd "$(dirname "$0")/../.."
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
ok() { if eval "$2"; then echo "PASS: figS3_awk.sh:$1"; else echo "FAIL: figS3_awk.sh:$1"; fi; }
key() { awk -F'\t' -v k="figS3_$1" '$1 == k { print $2 }' "$t/out"; }

# sweep: ab 2.4 plastic at n = 1..3 with <v> 1, 2, 3 e-3 (se 1e-4: both rises
# significant); ab 2 plastic with <v> 1.0, 1.05, 1.1 e-3 (se 1e-4: rises, not
# beyond the errors; n = 0 faster than n = 1); ab 2.8 with n = 2 below the k_T1 cut (not plastic:
# left out); ab 1.6 not made at n = 3; ab 1.2 failed at n = 1; seed 2 ignored
{
printf '# a synthetic sweep\n'
printf 'align_n\tab\talpha\tdt\tseed\trun_ok\tq\tq_se\tv\tv_se\tk_T1\n'
for n in 0 1 2 3; do
  printf '%s\t2.4\t-1.5\t0.02\t1\t1\t0.5\t0\t%s\t1e-4\t1e-3\n' $n $(awk -v n=$n 'BEGIN { print n == 0 ? 5e-4 : n * 1e-3 }')
  printf '%s\t2\t-1.4\t0.02\t1\t1\t0.4\t0\t%s\t1e-4\t1e-4\n' $n $(awk -v n=$n 'BEGIN { print n == 0 ? 1.2e-3 : 1e-3 + 5e-5 * n }')
  printf '%s\t2.8\t-1.7\t0.02\t1\t1\t0.6\t0\t%s\t1e-4\t%s\n' $n $(awk -v n=$n 'BEGIN { print n * 1e-3 + 1e-3 }') $([ $n = 2 ] && echo 1e-7 || echo 1e-3)
  if [ $n = 3 ]; then printf '3\t1.6\t-1.3\t0.02\t1\t-1\tnan\tnan\tnan\tnan\tnan\n'
  else printf '%s\t1.6\t-1.3\t0.02\t1\t1\t%s\t0\t1e-6\t1e-7\t0\n' $n $(awk -v n=$n 'BEGIN { print 0.3 + 0.01 * n }'); fi
  if [ $n = 1 ]; then printf '1\t1.2\t-1.1\t0.02\t1\t0\tnan\tnan\tnan\tnan\tnan\n'
  else printf '%s\t1.2\t-1.1\t0.02\t1\t1\t0.2\t0\t1e-7\t1e-8\t0\n' $n; fi
done
printf '0\t2.4\t-1.5\t0.02\t2\t1\t0.9\t0\t9\t0\t9\n'
} | awk 'BEGIN { FS = OFS = "\t" } /^#/ { print; next } !h { print $0, "cells_end"; h = 1; next }
         { print $0, ($1 == 0 && $2 == 2.4 && $5 == 1) ? 482 : 1000 }' > "$t/sweep.tsv"
# shear: rigid at 1.2 (0.2) and 1.6 (0.3), not rigid at 1.4, rigid outside
# (1, 2) at 0.6 (2.5): gamma_c over 0.2-0.3 and gamma_half over 1-1.3 from 2
# activities; G0 3 and 2 times Fig. 5's there (the 1.4 and 0.6 rows, 10 times, left out)
printf 'alpha_beta\tG0\tgamma_c\tgamma_half\trigid\n0.6\t0.2\t2.5\t0.7\t1\n1.2\t0.03\t0.2\t1\t1\n1.4\t9\t0.05\t0.1\t0\n1.6\t0.04\t0.3\t1.3\t1\n' > "$t/shear.tsv"
printf 'alpha_beta\tG0\tgamma_c\tgamma_half\trigid\n0.6\t0.02\t1\t0.5\t1\n1.2\t0.01\t1.5\t1.1\t1\n1.6\t0.02\t1.9\t1.6\t1\n' > "$t/ref5.tsv"
printf 'ab\trun_ok\tq\n2\t1\t0.35\n2.4\t1\t0.45\n' > "$t/ref3.tsv"
# C_Q at ab = 2.4: n = 1 crosses at 3, n = 2 at 5, n = 3 never (nan); far
# tails over R > 3 (rmax 6): n = 1 -0.1, n = 2 0.05 (bins 4..6: 0.1 0.05 0)
for n in 1 2 3; do
  { printf '# corr\nR\tC_v\tC_Q\tpairs\n'
    case $n in
      1) printf '1\t0\t0.5\t1\n2\t0\t0.2\t1\n3\t0\t0\t1\n4\t0\t-0.1\t1\n5\t0\t-0.1\t1\n6\t0\t-0.1\t1\n'; l=3 ;;
      2) printf '1\t0\t0.8\t1\n2\t0\t0.6\t1\n3\t0\t0.4\t1\n4\t0\t0.1\t1\n5\t0\t0.05\t1\n6\t0\t0\t1\n'; l=5 ;;
      3) printf '1\t0\t0.9\t1\n2\t0\t0.8\t1\n3\t0\t0.7\t1\n4\t0\t0.6\t1\n5\t0\t0.5\t1\n6\t0\t0.4\t1\n'; l=nan ;;
    esac
    printf '# v = 1; Cv_mean [2, 4] = 0; l_v = 1; l_Q = %s\n' $l; } > "$t/corr$n.tsv"
done
awk -v dt=0.02 -v q_min=0.2 -v v_min=5e-4 -v kT1_min=1e-5 -f recipes/figS3.awk \
    part=sweep "$t/sweep.tsv" part=shear "$t/shear.tsv" part=ref3 "$t/ref3.tsv" part=ref5 "$t/ref5.tsv" \
    corr=n1_ab2.4_dt0.02 "$t/corr1.tsv" corr=n2_ab2.4_dt0.02 "$t/corr2.tsv" corr=n3_ab2.4_dt0.02 "$t/corr3.tsv" \
    > "$t/out" 2> "$t/err"; rc=$?
ok runs "[ $rc -eq 0 ] && [ ! -s '$t/err' ]"
ok rows_seed1 "[ \"\$(key rows)\" = 20 ]"
ok notmade "[ \"\$(key notmade_runs)\" = n3_ab1.6_dt0.02 ]"
ok failed "[ \"\$(key failed_runs)\" = n1_ab1.2_dt0.02 ]"
# plastic at every n >= 1: ab 2 and 2.4 (2.8 has n = 2 below the k_T1 cut)
ok v_incr_of "[ \"\$(key v_incr_0.02_of)\" = 2 ]"
ok v_incr_strict "[ \"\$(key v_incr_0.02_n)\" = 2 ]"
ok v_incr_beyond_errors "[ \"\$(key v_incr_0.02_sig)\" = 1 ]"
# from n = 0 as well: only 2.4 has n = 0 plastic and slower (5e-4 < 1e-3);
# at 2, n = 0 (1.2e-3) is faster than n = 1
ok v_incr0 "[ \"\$(key v_incr0_0.02_n)\" = 1 ]"
ok lQ_nan_longest "[ \"\$(key lQ_rises_ab2.4_dt0.02)\" = 1 ] && [ \"\$(key n3_ab2.4_dt0.02_lQ)\" = nan ]"
ok CQfar "[ \"\$(key n1_ab2.4_dt0.02_CQfar)\" = -0.1 ] && [ \"\$(key n2_ab2.4_dt0.02_CQfar)\" = 0.05 ] && [ \"\$(key CQfar_nge1_min_ab2.4_dt0.02)\" = -0.1 ]"
ok gamma_c_soft_rigid "[ \"\$(key shear_n0_gamma_c_n)\" = 2 ] && [ \"\$(key shear_n0_gamma_c_min)\" = 0.2 ] && [ \"\$(key shear_n0_gamma_c_max)\" = 0.3 ]"
ok gamma_c_ref "[ \"\$(key shear_ref_gamma_c_min)\" = 1.5 ] && [ \"\$(key shear_ref_gamma_c_max)\" = 1.9 ]"
ok gamma_half "[ \"\$(key shear_n0_gamma_half_n)\" = 2 ] && [ \"\$(key shear_n0_gamma_half_min)\" = 1 ] && [ \"\$(key shear_n0_gamma_half_max)\" = 1.3 ] && [ \"\$(key shear_ref_gamma_half_min)\" = 1.1 ] && [ \"\$(key shear_ref_gamma_half_max)\" = 1.6 ]"
ok G0_ratio "[ \"\$(key shear_G0_ratio_n)\" = 2 ] && [ \"\$(key shear_G0_ratio_min)\" = 2 ] && [ \"\$(key shear_G0_ratio_max)\" = 3 ]"
ok cells "[ \"\$(key n0_ab2.4_dt0.02_cells)\" = 482 ] && [ \"\$(key n1_ab2.4_dt0.02_cells)\" = 1000 ]"
ok rigid_abs "[ \"\$(key shear_n0_rigid_abs)\" = '0.6 1.2 1.6' ]"
# q over n = 1..3 above ab = 1: spread 0.01 at 1.6 (0.31, 0.32; n = 3 missing)
# and 0 elsewhere; departure from Fig. 3: 0.05 at 2 (0.4 against 0.35) and 2.4
ok q_spread "[ \"\$(key q_spread_n123_max)\" = 0.01 ] && [ \"\$(key q_spread_n123_ab)\" = 1.6 ]"
ok q_dev_ref "[ \"\$(key q_dev_ref_n123_max)\" = 0.05 ]"
# a missing cut is an error, nothing on stdout
awk -v dt=0.02 -f recipes/figS3.awk part=sweep "$t/sweep.tsv" > "$t/out2" 2> "$t/err2"; rc=$?
ok missing_cut "[ $rc -eq 2 ] && grep -q 'kT1_min' '$t/err2' && [ ! -s '$t/out2' ]"
