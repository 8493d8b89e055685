#!/bin/bash
# Where the step kernels sit in vmsim (src/core/kernels.ld, par.h): in a
# section of their own, .text.vmstep, starting KERNEL_PAD bytes past a page
# boundary (0 to 48: the Makefile's choice, one of make bench-pad's four),
# executable and not writable, and holding every function par.h marks
# PAR_KERNEL (their names from the sources), none with a fused
# multiply-add.  If a build dropped the
# linker script, the kernels would move with every other change again
# (docs/PERFORMANCE.md, sessions 14 and 15).
set -u
BIN=${BIN:-bin}
pass() { echo "PASS: kernels.sh:$1"; }
fail() { echo "FAIL: kernels.sh:$1${2:+: $2}"; }
if ! command -v readelf >/dev/null || ! command -v nm >/dev/null; then
    echo "SKIP: kernels.sh:kernels_in_own_section: readelf or nm missing (binutils)"; exit 0
fi
sec=$(readelf -SW "$BIN/vmsim" | awk '$2 == ".text.vmstep" { print $4, $6, $8; exit }')
if [ -z "$sec" ]; then fail kernels_in_own_section "no .text.vmstep in $BIN/vmsim"; exit 0; fi
set -- $sec
addr=$((16#$1)) size=$((16#$2)) flags=$3
# and the vector variants of simd.h (SIMD_TARGET_AVX2, _AVX512) up to the
# level simd=auto takes here (vmsim --version): a build that compiles none
# takes base
auto=$("$BIN/vmsim" --version | sed -n 's/.*simd=auto is \([a-z0-9]*\).*/\1/p')
case $auto in avx512) x86='SIMD_TARGET_[A-Z0-9]*' ;; avx2) x86=SIMD_TARGET_AVX2 ;; *) x86=NONE ;; esac
names=$(grep -ho "PAR_KERNEL \($x86 \)\?static [a-z]* *[a-z_0-9]*(" src/core/*.c |
    sed 's/.* \([a-z_0-9]*\)($/\1/' | sort -u)
nk=$(echo "$names" | grep -c .)
outside=""
for f in $names; do
    a=$(nm "$BIN/vmsim" | awk -v f="$f" '$3 == f { print $1; exit }')
    if [ -z "$a" ] || [ $((16#$a)) -lt $addr ] || [ $((16#$a)) -ge $((addr + size)) ]; then outside="$outside $f"; fi
done
off=$((addr % 4096))
if [ $nk -ge 10 ] && [ -z "$outside" ] && [ $off -lt 64 ] && [ "$flags" = AX ]; then
    pass kernels_in_own_section
else
    fail kernels_in_own_section "$nk kernels, outside the section:${outside:- none}; offset in its page $off; flags $flags"
fi
# no fused multiply-add in the kernels (-ffp-contract=off): a variant with
# one would round differently from the others (simd.h)
if command -v objdump >/dev/null; then
    nfma=$(objdump -d -j .text.vmstep "$BIN/vmsim" | grep -cE '\svfn?m(add|sub)[0-9]')
    [ "$nfma" -eq 0 ] && pass kernels_no_fma || fail kernels_no_fma "$nfma fused multiply-adds in .text.vmstep"
else
    echo "SKIP: kernels.sh:kernels_no_fma: objdump missing (binutils)"
fi
exit 0
