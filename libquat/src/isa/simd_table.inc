/*
 * simd_table.inc — the kernel table of one ISA (the scalar one included), included once at the
 * end of isa_<name>.c after both precision passes of kernels.inc. Define
 * LQ_TABLE_NAME and LQ_TABLE_ISA first. Ops kernels.inc has no SIMD
 * kernel for are the scalar kernels (the k_<op>_? names below resolve to
 * lq_ks_<op>_?); the initialisers are generated from the op list, in its
 * order.
 */
#define k_sample_track_f lq_ks_sample_track_f
#define k_sample_track_d lq_ks_sample_track_d
#define k_to_euler_f lq_ks_to_euler_f
#define k_to_euler_d lq_ks_to_euler_d
#define k_angular_distance_f lq_ks_angular_distance_f

/* Tables that must equal the core bit for bit (the scalar one) keep the
 * loops over the core for the approximate kernels. */
#ifdef LQ_KERNELS_EXACT_ONLY
#  define k_slerp_f lq_ks_slerp_f
#  define k_slerp_d lq_ks_slerp_d
#  define k_from_euler_f lq_ks_from_euler_f
#  define k_from_euler_d lq_ks_from_euler_d
#  define k_angular_distance_d lq_ks_angular_distance_d
#endif

#define LQ_KERNEL_INIT_K_F_(ret, name, args) k_##name##_f,
#define LQ_KERNEL_INIT_K_D_(ret, name, args) k_##name##_d,

const lq_kernels LQ_TABLE_NAME = {
    LQ_TABLE_ISA,
    {LQ_KERNEL_OPS_F(LQ_KERNEL_INIT_K_F_)},
    {LQ_KERNEL_OPS_D(LQ_KERNEL_INIT_K_D_)},
};
