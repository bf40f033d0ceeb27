/* Instantiate a model/ *_impl.h file in single precision.  See rw_real.h. */
#include "rw_real.h"
#define RW_REAL float
#define RW_SFX f32
#define RW_C(x) ((float)(x))
#define RW_IS_F32 1
#define RW_REAL_EPS RW_EPS_F32
#define RW_ISFINITE rw_isfinite_f32
