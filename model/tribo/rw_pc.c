/* Patir-Cheng flow and shear-stress factors, both precisions, one template. */
#include "rw_pc.h"
#include "rw_math.h"

#include "rw_real_f32.h"
#include "rw_pc_impl.h"
#include "rw_real_end.h"

#include "rw_real_f64.h"
#include "rw_pc_impl.h"
#include "rw_real_end.h"
