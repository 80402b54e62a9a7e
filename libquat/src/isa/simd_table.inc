/*
 * simd_table.inc — the kernel table of one ISA (the scalar one included),
 * included once at the end of isa_<name>.c after both precision passes of
 * kernels.inc. Define LQ_TABLE_NAME and LQ_TABLE_ISA first. The
 * initialisers are generated from the op list, in its order: entry
 * `name` is k_<name>_f / _d, this ISA's kernel.
 */
#include "kernels_widened.inc"

/* The table that must equal the core bit for bit (the scalar one) keeps
 * the loops over the core (lq_ks_*) for the approximate kernels. */
#ifdef LQ_KERNELS_EXACT_ONLY
#  define k_sample_track_f lq_ks_sample_track_f
#  define k_sample_track_d lq_ks_sample_track_d
#  define k_to_euler_f lq_ks_to_euler_f
#  define k_to_euler_d lq_ks_to_euler_d
#  define k_slerp_f lq_ks_slerp_f
#  define k_slerp_d lq_ks_slerp_d
#  define k_from_euler_f lq_ks_from_euler_f
#  define k_from_euler_d lq_ks_from_euler_d
#  define k_angular_distance_f lq_ks_angular_distance_f
#  define k_angular_distance_d lq_ks_angular_distance_d
#endif

#define LQ_KERNEL_INIT_K_F_(ret, name, args) k_##name##_f,
#define LQ_KERNEL_INIT_K_D_(ret, name, args) k_##name##_d,

const lq_kernels LQ_TABLE_NAME = {
    LQ_TABLE_ISA,
    {LQ_KERNEL_OPS_F(LQ_KERNEL_INIT_K_F_)},
    {LQ_KERNEL_OPS_D(LQ_KERNEL_INIT_K_D_)},
};
