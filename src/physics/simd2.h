/* simd2.h - internal: two doubles as one SSE2 register (GCC/Clang vector
 * extension, baseline x86-64; other targets lower it to scalar code).  Used
 * for sums kept as an even-index and an odd-index partial sum: lane 0 and
 * lane 1 see exactly the operations of the scalar two-way sums. */
#ifndef BALLAST_SIMD2_H
#define BALLAST_SIMD2_H

#include <string.h>

typedef double v2d __attribute__((vector_size(16)));

/* unaligned load of p[0], p[1] */
static inline v2d ld2(const double *p) {
  v2d v;
  memcpy(&v, p, sizeof v);
  return v;
}

/* unaligned store of v to p[0], p[1] */
static inline void st2(double *p, v2d v) { memcpy(p, &v, sizeof v); }

/* v2d with both lanes x */
static inline v2d bc2(double x) { return (v2d){x, x}; }

#endif
