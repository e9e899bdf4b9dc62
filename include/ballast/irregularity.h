/* irregularity.h - vertical track irregularity r(x), positive downward
 * (paper Sect. 4, Fig. 4; share/doc/model.md "corresponding assumption").
 * A profile is evaluated with its first two derivatives, which enter the
 * contact kinematics (u = w_r + r, u' ..., u'' ...). */
#ifndef BALLAST_IRREGULARITY_H
#define BALLAST_IRREGULARITY_H

#include <stdint.h>
#include "ballast/error.h"

/* Power spectral density S(Omega) [m^2/(rad/m)], Omega [rad/m]. */
typedef enum { BL_PSD_GERMAN = 0, BL_PSD_FRA = 1, BL_PSD_TABLE = 2 } bl_psd_kind;
typedef struct bl_psd {
  char name[64];
  bl_psd_kind kind;
  double A, Omega_c, Omega_r, k;  /* German: A Oc^2/((O^2+Or^2)(O^2+Oc^2)); FRA: k A Oc^2/(O^2(O^2+Oc^2)) [SI] */
  int n; double *omega, *S;       /* TABLE: log-log interpolated, owned */
  double lambda_min, lambda_max;  /* recommended band [m] (0 = none) */
} bl_psd;

/* Built-in families by name: german-low, german-high, fra1..fra6. */
int bl_psd_builtin(const char *name, bl_psd *psd, bl_error *err);
double bl_psd_eval(const bl_psd *psd, double Omega);
int bl_psd_copy(bl_psd *dst, const bl_psd *src, bl_error *err);
void bl_psd_free(bl_psd *psd);

/* A realised profile: sum of cosines or a quintic-Hermite interpolant of data. */
typedef struct bl_profile bl_profile;

/* Sum of ncos cosines, amplitudes sqrt(2 S(Omega_i) dOmega) with S averaged
 * over each of the ncos equal bins of Omega (so sum a^2/2 = integral of S over
 * the band; lambda_min = lambda_max = 0 selects the PSD's band), uniform phases
 * from a counter-based generator keyed by seed (same seed -> same profile on
 * every machine), over wavelengths [lambda_min, lambda_max] [m].  x0 is the
 * start of the track (point A); r = 0 for x < x0.  The sum is tabulated once
 * (r, r', r'' exact at nodes spaced <= lambda_min/32) on [x0, x0 + length_m]
 * and evaluated by quintic Hermite interpolation, so evaluation is O(1);
 * beyond x0 + length_m r is held constant.  taper_m is the length of the C2
 * taper window t^3 (10 - 15 t + 6 t^2), t = (x - x0)/taper_m, applied from x0. */
int bl_profile_psd(const bl_psd *psd, uint64_t seed, double lambda_min, double lambda_max,
                   int ncos, double x0, double length_m, double taper_m, bl_profile **out,
                   bl_error *err);
/* Interpolate data x[i] (strictly increasing) r[i] [m] twice-differentiably. */
int bl_profile_data(const double *x, const double *r, int n, bl_profile **out, bl_error *err);
/* Smooth track. */
int bl_profile_none(bl_profile **out, bl_error *err);
/* r, r', r'' at x (any may be NULL).  Outside the data range r is held constant. */
void bl_profile_eval(const bl_profile *p, double x, double *r, double *r1, double *r2);
void bl_profile_free(bl_profile *p);

/* An irregularity CSV on the text src[0..len) (NUL-terminated at len,
 * modified in place) into malloc'ed arrays: x [m] strictly increasing,
 * |r| <= 0.1 m, at least 2 rows; an optional header row, ',' ';' or blanks
 * between the two columns, '#' comments, any line ending, a UTF-8 byte
 * order mark.  path only names the file in messages (the text of a bad
 * line is never shown).  The fuzz target's entry. */
int bl_irregularity_csv_buffer(char *src, size_t len, const char *path, double **x, double **r,
                               int *n, bl_error *err);

/* Uniform double in [0,1) from (seed, stream, index): splitmix64-based, portable. */
double bl_rand_uniform(uint64_t seed, uint64_t stream, uint64_t index);

#endif
