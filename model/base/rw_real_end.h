/* End one instantiation started by rw_real_f32.h or rw_real_f64.h. */
#undef RW_REAL
#undef RW_SFX
#undef RW_C
#undef RW_IS_F32
#undef RW_REAL_EPS
#undef RW_ISFINITE
