/* Compressible orifice flow, both precisions, one template. */
#include "rw_gas.h"
#include "rw_math.h"

#include "rw_real_f32.h"
#include "rw_gas_impl.h"
#include "rw_real_end.h"

#include "rw_real_f64.h"
#include "rw_gas_impl.h"
#include "rw_real_end.h"
