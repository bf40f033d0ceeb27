/* Elementary functions, both precisions, from one template. */
#include "rw_math.h"

#include "rw_real_f32.h"
#include "rw_math_impl.h"
#include "rw_real_end.h"

#include "rw_real_f64.h"
#include "rw_math_impl.h"
#include "rw_real_end.h"
