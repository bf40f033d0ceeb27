/* Greenwood-Tripp contact, both precisions, from one template. */
#include "rw_gt.h"
#include "rw_math.h"

#include "rw_real_f32.h"
#include "rw_gt_impl.h"
#include "rw_real_end.h"

#include "rw_real_f64.h"
#include "rw_gt_impl.h"
#include "rw_real_end.h"
