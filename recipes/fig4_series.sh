#!/bin/sh
# recipes/fig4_series.sh - the time series of one run for Figs. 4(b,c), 4(f)
# and S2(a): per frame, the mean cell speed and the +-1/2 defects by both
# methods of vmanalyze defects, joined on the frame time.
#
#   sh recipes/fig4_series.sh VMANALYZE RUN NX
#
# Columns:
#   time        frame time
#   v           <|v_J|> over live cells (vmanalyze velocity series=1: the
#               saved two-step velocities of the frame, or frame
#               differences for a file without them, as its comment says)
#   N_plus N_minus N_dp net_charge
#               vmanalyze defects, the paper's algorithm (Appendix D,
#               q_th = 0.2), NX x NX grid
#   N_plus_pl N_minus_pl N_dp_pl net_charge_pl
#               the same with method=plaquette (charge-neutral)
# One row per frame of vmanalyze velocity series=1: every frame with saved
# velocities, every frame but the last for a file without them.  Comment
# lines: the velocity source line of vmanalyze velocity, and the settings
# line of each defects call.
set -e
A=$1 RUN=$2 NX=$3
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
"$A" velocity "$RUN" series=1 > "$t/v"
"$A" defects "$RUN" nx="$NX" ny="$NX" > "$t/p"
"$A" defects "$RUN" nx="$NX" ny="$NX" method=plaquette > "$t/q"
grep '^# velocities:' "$t/v"
grep '^# method' "$t/p" "$t/q" | sed 's/^[^:]*://'
awk -F'\t' '
    FNR == 1 { f++ }
    /^#/ { next }
    !h[f] { for (i = 1; i <= NF; i++) c[f, $i] = i; h[f] = 1; next }
    f == 1 { n++; tm[n] = $c[1, "t0"]; v[n] = $c[1, "v"]; next }
    f == 2 { p[$1] = $c[2, "N_plus"] "\t" $c[2, "N_minus"] "\t" $c[2, "N_dp"] "\t" $c[2, "net_charge"]; next }
    f == 3 { q[$1] = $c[3, "N_plus"] "\t" $c[3, "N_minus"] "\t" $c[3, "N_dp"] "\t" $c[3, "net_charge"]; next }
    END {
        print "time\tv\tN_plus\tN_minus\tN_dp\tnet_charge\tN_plus_pl\tN_minus_pl\tN_dp_pl\tnet_charge_pl"
        for (i = 1; i <= n; i++) {
            if (!(tm[i] in p) || !(tm[i] in q)) { print "fig4_series.sh: no defects at t = " tm[i] > "/dev/stderr"; exit 1 }
            print tm[i] "\t" v[i] "\t" p[tm[i]] "\t" q[tm[i]]
        }
    }' "$t/v" "$t/p" "$t/q"
