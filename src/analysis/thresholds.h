/* thresholds.h - the cuts that turn steady-state summaries into states.
 *
 * One definition, used by the C programs (phase.c, summary.c, vmanalyze,
 * vmphase) and, through recipes/common.mk, which reads the #define lines
 * below, by every recipe and awk script that classifies a run.  Each value
 * is written as a plain decimal literal on its own #define line so that
 * both the compiler and make can read it; VM_STR gives the same literal as
 * a string for key tables and --help.
 *
 *   VM_V_MIN    5e-4   <v> below this is "negligible cell motion" (the
 *                      paper's own cut, Appendix D): a solid, and <C_v> = 0
 *   VM_Q_MIN    0.2    q below this is isotropic (the paper's cut for a
 *                      nearly isotropic cell, Appendix D)
 *   VM_T_MIN    0.01   <T> below this is a vanishing tension (gas): about
 *                      1 % of the tension at P0 = -0.5, where T ~ 0.9
 *   VM_DEV_FRAC 0.5    a nematic tissue whose <|dev sigma_el|> is below
 *                      this fraction of the deep solid's is a liquid
 *   VM_KT1_MIN  1e-5   k_T1 below this is no rearrangement: one T1 per cell
 *                      every 1e5 time units, 200 T1s over the 2e4 window of a
 *                      1000-cell tissue, far below sustained flow
 */
#ifndef VM_THRESHOLDS_H
#define VM_THRESHOLDS_H

#define VM_V_MIN 5e-4
#define VM_Q_MIN 0.2
#define VM_T_MIN 0.01
#define VM_DEV_FRAC 0.5
#define VM_KT1_MIN 1e-5

#define VM_STR_(x) #x
#define VM_STR(x) VM_STR_(x)

#endif
