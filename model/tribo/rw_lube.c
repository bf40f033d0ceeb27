/* Lubricant rheology, both precisions, one template. */
#include "rw_lube.h"
#include "rw_math.h"

#include "rw_real_f32.h"
#include "rw_lube_impl.h"
#include "rw_real_end.h"

#include "rw_real_f64.h"
#include "rw_lube_impl.h"
#include "rw_real_end.h"
