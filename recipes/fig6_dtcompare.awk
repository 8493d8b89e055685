# recipes/fig6_dtcompare.awk - the states of the points made at both steps
# (recipes/fig6.mk, the preview's numbers).
#
#   awk -v tag=preview -f recipes/fig6_dtcompare.awk states.tsv states_dt0.01.tsv
#
# Input: two vmphase states files (dt = 0.02, then dt = 0.01).  Output: key
# value rows fig6<tag>_dtcmp_n (points with a state at both steps),
# fig6<tag>_dtcmp_same (the same state at both), fig6<tag>_dtcmp_changes
# (each point whose state changes, as P0/ab:state_at_0.02>state_at_0.01,
# separated by spaces; "none" if there is none), fig6<tag>_dtcmp_changed (how
# many change) and fig6<tag>_dtcmp_to_plastic (how many of those are plastic
# solids at dt = 0.01).
BEGIN { FS = "\t" }
FNR == 1 { f++; hdr = 0 }
/^#/ || $0 == "" { next }
!hdr { delete c; for (i = 1; i <= NF; i++) c[$i] = i; hdr = 1; next }
{ s = $(c["state_name"]); if (s == "none") next; k = ($(c["P0"]) + 0) "/" ($(c["alpha_beta"]) + 0)
  if (f == 1) { st[k] = s; order[++n] = k } else st2[k] = s }
END {
    for (i = 1; i <= n; i++) { k = order[i]; if (!(k in st2)) continue
        both++; if (st[k] == st2[k]) same++; else { ch = ch (ch == "" ? "" : " ") k ":" st[k] ">" st2[k]; nch++
            if (st2[k] == "plastic_solid") topl++ } }
    pre = "fig6" tag "_dtcmp_"
    printf "%sn\t%d\n%ssame\t%d\n%schanges\t%s\n", pre, both, pre, same, pre, ch == "" ? "none" : ch
    printf "%schanged\t%d\n%sto_plastic\t%d\n", pre, nch, pre, topl
}
