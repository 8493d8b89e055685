#!/bin/bash
# The scripts behind Figs. 4 and S2 against known answers:
#   recipes/fig4_series.sh on a synthetic trajectory (vmanalyze synth: a
#     +1/2 and a -1/2 defect moving rigidly with speed V, no saved
#     velocities): every frame but the last (frame differences have no lag
#     there) has <v> = V, one defect
#     of each sign by both methods, N_dp = 1, net charge 0;
#   recipes/fig4_row.sh on a hand-made series and C_v table: the window
#     means, standard deviations, fractions and the corr summary line.
# Prints "PASS: name" / "FAIL: name" lines.  Environment: BIN (default bin).
set -u
BIN=${BIN:-bin}
A="$BIN/vmanalyze"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS: fig4_recipes.sh:$1"; }
fail() { echo "FAIL: fig4_recipes.sh:$1${2:+: $2}"; }

V=0.003
"$A" synth "$T/def.h5" N=400 frames=4 vx=$V q=defects >/dev/null 2>&1 || { fail setup synth; exit 0; }
if sh recipes/fig4_series.sh "$A" "$T/def.h5" 16 >"$T/s" 2>"$T/e"; then
    awk -F'\t' -v V=$V '/^#/ { next } !h { h = 1; next }
        { n++; d = $2 - V; if (d < 0) d = -d
          if (d > 1e-9 || $3 != 1 || $4 != 1 || $5 != 1 || $6 != 0 || $7 != 1 || $8 != 1 || $9 != 1 || $10 != 0) bad++ }
        END { exit !(n == 3 && bad == 0) }' "$T/s" && grep -q '^# velocities: frame differences' "$T/s" &&
        pass series_known_answers || fail series_known_answers "$(cat "$T/s")"
else fail series_known_answers "$(cat "$T/e")"; fi

# a series of 6 frames, window from t = 2: frames 2..5
printf '# made by hand\ntime\tv\tN_plus\tN_minus\tN_dp\tnet_charge\tN_plus_pl\tN_minus_pl\tN_dp_pl\tnet_charge_pl\n' >"$T/ser"
printf '%s\n' "0	9	9	9	9	0	9	9	9	0" "1	9	9	9	9	0	9	9	9	0" \
    "2	1	2	1	1	0.5	2	2	2	0" "3	2	2	2	2	0	2	2	2	0" \
    "4	3	1	2	1	-0.5	3	3	3	0" "5	4	2	2	2	0	2	2	2	0" >>"$T/ser"
printf 'R\tC_v\tC_Q\tpairs\n1\t0.5\t0.9\t10\n2\t-0.1\t0.5\t20\n# v = 2.5; Cv_mean [2, 4] = 0.25; l_v = 1.833; l_Q = nan\n' >"$T/cor"
printf 'R\tC_v\tC_Q\tpairs\n1\t0.9\t0.9\t10\n# v = 0.1; Cv_mean [2, 4] = 0.6; l_v = 5.5; l_Q = nan\n' >"$T/cord"
row=$(sh recipes/fig4_row.sh 2.4 0.01 100 2 "$T/ser" "$T/cor" "$T/cord")
row0=$(sh recipes/fig4_row.sh 2.4 0.01 100 2 "$T/ser" "$T/cor")
hdr=$(sh recipes/fig4_row.sh --header)
# frames 4, v mean 2.5 sd sqrt(5/3), Ndp 1.5 sd sqrt(1/3), Ndp_pl 2.25 sd 0.5, net_abs 0.25,
# unbalanced 0.5, min 2, max 3, is2 0.75, Cv 0.25, l_v 1.833, R_last 2, Cv_last -0.1,
# and from the displacement table Cv_disp 0.6, l_v_disp 5.5 (nan without it);
# then C_v(1) of each table, 0.5 and 0.9 (nan without it), and the
# displacement speed of its summary line, 0.1 (nan without it)
want="2.4	0.01	100	4	2.5	1.29099	1.5	0.57735	2.25	0.5	0.25	0.5	2	3	0.75	0.25	1.833	2	-0.1"
[ "$row" = "$want	0.6	5.5	0.5	0.9	0.1" ] && [ "$row0" = "$want	nan	nan	0.5	nan	nan" ] &&
    [ "$(echo "$hdr" | awk -F'\t' '{ print NF }')" = "$(echo "$row" | awk -F'\t' '{ print NF }')" ] &&
    pass row_known_answers || fail row_known_answers "got '$row' / '$row0'"
exit 0
