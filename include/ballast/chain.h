/* chain.h - natural modes of a chain of Euler-Bernoulli spans on rigid
 * supports (share/doc/model.md "Multi-span decks").
 *
 * Span s (local 0 <= xi <= L_s, k_s^4 = omega^2 rhoA_s / EI_s):
 *   phi_s = a cos(k xi) + b sin(k xi) + c e^(-k xi) + d e^(-k (L_s - xi))
 * (the exponential pair in place of cosh, sinh keeps every coefficient of
 * order one for high modes).  Supports (deflection zero at all of them):
 *   pinned end       phi = 0, phi'' = 0
 *   clamped end      phi = 0, phi'  = 0
 *   joint            each deck end pinned; the decks do not interact in
 *                    bending, so the chain splits there into groups
 *   continuous       phi_s(L_s) = phi_s+1(0) = 0, phi_s'(L_s) = phi_s+1'(0),
 *                    EI_s phi_s''(L_s) = EI_s+1 phi_s+1''(0)
 * Frequencies: per group of spans joined by continuous supports, the
 * Wittrick-Williams count J(omega) = sum_s J0_s + s{K(omega)} (J0_s the
 * clamped-clamped frequencies of span s below omega, s{K} the negative
 * eigenvalues of the exact rotational dynamic stiffness matrix of the
 * support rotations), bisected to the round-off of omega; J counts
 * multiple roots correctly, so no root is missed.  Shapes: the null space
 * of the 4 n_g x 4 n_g boundary-condition matrix (SVD), one vector per
 * multiplicity, mass-normalised (int rhoA phi^2 dx = 1 over the chain) and
 * mass-orthogonalised; the sign makes the largest |phi| positive.
 * Damping: zeta_m = sum_s zeta_s int_s rhoA phi_m^2 (the share of the
 * mode's kinetic energy in span s), which is the span's zeta for a mode of
 * one deck.  The rail, the ballast (kz, kx, cob) and soil supports are not
 * part of these modes. */
#ifndef BALLAST_CHAIN_H
#define BALLAST_CHAIN_H

#include "ballast/deck.h"
#include "ballast/error.h"

#define BL_CHAIN_MAX_MODES 2000

typedef struct bl_chain_modes {
  int n;                        /* modes, ascending frequency */
  bl_deck deck;                 /* the layout used (n >= 1) */
  double x0[BL_SPANS_MAX + 1];  /* start of each span along the deck; x0[deck.n] = total length [m] */
  double *omega, *f_Hz, *zeta;  /* [rad/s], [Hz], energy-weighted span zeta */
  int *first, *last;            /* spans of the mode's group (the shape is zero outside) */
  double *k;                    /* n * deck.n wavenumbers [1/m] */
  double *c;                    /* n * deck.n * 4 shape coefficients a, b, c, d [kg^-1/2] */
} bl_chain_modes;

/* The modes of deck d (d->n >= 1).  f_max_Hz > 0: every mode up to f_max
 * (relative tolerance 1e-9), an error when that is more than nmax;
 * f_max_Hz <= 0: the lowest nmax modes. */
int bl_chain_modes_new(const bl_deck *d, int nmax, double f_max_Hz, bl_chain_modes **out, bl_error *err);
void bl_chain_modes_free(bl_chain_modes *cm);
/* Span of deck position x (0 .. total length; a support belongs to the span on its left, x = 0 to span 0). */
int bl_chain_span_at(const bl_chain_modes *cm, double x);
/* Mode m and its derivatives 0..3 at local position xi of span s. */
void bl_chain_mode_local(const bl_chain_modes *cm, int m, int s, double xi, double d[4]);
/* Mode m and its first two derivatives at deck position x (NULL allowed). */
void bl_chain_mode_eval(const bl_chain_modes *cm, int m, double x, double *phi, double *d1, double *d2);
/* The Wittrick-Williams count: modes of the deck with circular frequency below omega. */
int bl_chain_count_below(const bl_deck *d, double omega);

#endif
