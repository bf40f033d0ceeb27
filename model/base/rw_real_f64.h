/* Instantiate a model/ *_impl.h file in double precision.  See rw_real.h. */
#include "rw_real.h"
#define RW_REAL double
#define RW_SFX f64
#define RW_C(x) ((double)(x))
#define RW_IS_F32 0
#define RW_REAL_EPS RW_EPS_F64
#define RW_ISFINITE rw_isfinite_f64
