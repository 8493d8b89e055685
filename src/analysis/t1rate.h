/* t1rate.h - the T1 rate and an independent count of neighbour exchanges.
 *
 *   k_T1 = N_T1 / (tau N)   (Appendix D)
 *
 * N_T1 comes from /frames/t1_count (the simulator's cumulative count):
 * N_T1 = t1_count(k1) - t1_count(k0) over a window of duration
 * tau = t(k1) - t(k0).  N is the number of live cells: with T2 extrusions
 * (vmsim t2_area) cells disappear during the window, and vmanalyze takes
 * N = the mean number of live cells over the window's frames k0..k1 (for
 * one frame interval, the mean of its two frames).
 *
 * As a check that needs nothing but the cell lists, t1rate_new_contacts
 * counts the pairs of cells that share an edge in a later frame but not in
 * an earlier one.  Each T1 makes exactly one new contact, so between
 * consecutive frames this equals the number of T1s unless a contact made
 * is lost again (or one lost is remade) before the next frame; the paper
 * notes that immediate reversals do not occur with the energy criterion.
 * Extruded cells have no contacts, and a T2 makes no new contact (the three
 * cells it joins at one vertex touched already), so T2s do not count. */
#ifndef VM_T1RATE_H
#define VM_T1RATE_H

#include "mech.h"

/* The contacts of a tissue: for cell c, its distinct edge neighbours
 * nbr[c*MESH_KMAX .. + nn[c]), sorted. */
typedef struct {
    int N;
    int *nbr, *nn;
} t1rate_contacts_t;

t1rate_contacts_t *t1rate_contacts_alloc(int N);
void t1rate_contacts_free(t1rate_contacts_t *c);

/* Contacts of mesh m (w: a geometry workspace for m's sizes, used for the
 * cells across each edge). */
void t1rate_contacts(t1rate_contacts_t *c, const mesh_t *m, mech_ws_t *w);

/* Number of contacts (I < J) in after that are not in before. */
long t1rate_new_contacts(const t1rate_contacts_t *before, const t1rate_contacts_t *after);

/* N_T1 / (tau N); N may be a mean number of live cells. */
double t1rate_rate(long long n_t1, double tau, double N);

#endif
