/* train.h - train subsystem (paper Sect. 2.3, eqs. 13-17).
 * A train is a sequence of cars.  Each car is one of
 *  - BL_CAR_10DOF: car body (u_p, phi_p), two bogies (u_s, phi_s), four axles,
 *  - BL_CAR_2DOF:  sprung mass on one axle (Table 2 of the paper),
 *  - BL_CAR_LOADS: moving constant axle loads (no vehicle dynamics).
 * DOF order of a 10-DOF car: [u_p, phi_p, u_s1, phi_s1, u_s2, phi_s2,
 * u_a1, u_a2, u_a3, u_a4] (internal DOFs first, axle DOFs last); of a 2-DOF
 * car: [u_s, u_a].  Displacements positive downward, rotations positive
 * nose-down (front axle down).  Axle 1 is the leading axle of the car. */
#ifndef BALLAST_TRAIN_H
#define BALLAST_TRAIN_H

#include <stddef.h>
#include "ballast/error.h"

#define BL_MAX_CAR_AXLES 8
#define BL_NAME_MAX 64

typedef enum { BL_CAR_10DOF = 0, BL_CAR_2DOF = 1, BL_CAR_LOADS = 2 } bl_car_kind;

typedef struct bl_car {
  bl_car_kind kind;
  /* 10-DOF parameters (SI); the 2-DOF car uses ms (sprung), ma, ka, ca */
  double mp, Ip;      /* car body mass [kg], pitch inertia [kg m^2] */
  double ms, Is;      /* bogie mass [kg] (each), bogie pitch inertia [kg m^2] */
  double ma;          /* axle (wheelset) mass [kg] (each) */
  double ka, ca;      /* primary suspension per axle [N/m], [N s/m] */
  double ks, cs;      /* secondary suspension per bogie [N/m], [N s/m] */
  double hs;          /* half bogie pivot spacing [m] */
  double ha;          /* half wheelbase [m] */
  /* geometry: distance from the car's front coupler to its first axle and
   * overall length over couplers [m] */
  double front_m, length_m;
  /* moving loads: axle offsets from the first axle of the car [m] and
   * static loads [N]; for dynamic cars these are filled by bl_train_finish */
  int naxles;
  double axle_off_m[BL_MAX_CAR_AXLES];
  double axle_load_N[BL_MAX_CAR_AXLES];
} bl_car;

typedef struct bl_train {
  char name[BL_NAME_MAX];
  int ncars;
  bl_car *cars;       /* owned */
} bl_train;

/* Axles of a train, leading axle first. */
typedef struct bl_axles {
  int n;
  double *d_m;        /* distance behind the leading axle [m], d_m[0] = 0 */
  double *load_N;     /* static axle load on a rigid track [N] */
  double *mass_kg;    /* unsprung (axle) mass moving with the rail [kg]; 0 for loads */
  int *car;           /* car index of each axle */
  int *local;         /* index of the axle within its car */
} bl_axles;

/* Allocate ncars zeroed cars (name copied). */
int bl_train_init(bl_train *t, const char *name, int ncars, bl_error *err);
void bl_train_free(bl_train *t);
int bl_train_copy(bl_train *dst, const bl_train *src, bl_error *err);
/* Validate car parameters and fill axle offsets/static loads of dynamic cars
 * (static equilibrium on a rigid track, eq. 13 with u_axle = 0). */
int bl_train_finish(bl_train *t, bl_error *err);
/* Total axle count and length over couplers [m]. */
int bl_train_axle_count(const bl_train *t);
double bl_train_length(const bl_train *t);
/* Static load on the track: the axle loads on any
 * BL_LOAD_WINDOW_M of track add up to at most BL_LOAD_WINDOW_MAX_N.  Two
 * wheelsets cannot stand closer than a wheel diameter (about 0.6 to 1 m), so
 * 1 m of track carries at most one axle of a real train, and the bound is the
 * physical range each axle is checked against (10 MN, some 25 times the
 * heaviest heavy-haul axle of about 40 t); stacked zero-length cars put
 * 1e12 N on one point. */
#define BL_LOAD_WINDOW_M 1.0
#define BL_LOAD_WINDOW_MAX_N 1e7
/* Axle list (caller frees with bl_axles_free); refuses a train over the
 * load per metre above. */
int bl_train_axles(const bl_train *t, bl_axles *ax, bl_error *err);
void bl_axles_free(bl_axles *ax);

/* Car matrices of eq. (13) for one car: n = number of car DOFs (10, 2 or 0),
 * ni = internal DOFs (n - naxles).  M, C, K are n*n row-major, caller-owned
 * (size at least 100).  Returns n. */
int bl_car_dofs(const bl_car *c, int *ni);
void bl_car_matrices(const bl_car *c, double *M, double *C, double *K);

#endif
