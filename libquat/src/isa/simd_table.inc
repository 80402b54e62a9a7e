/*
 * simd_table.inc — the kernel table of one ISA (the scalar one included),
 * included once at the end of isa_<name>.c after both precision passes of
 * kernels.inc. Define LQ_TABLE_NAME and LQ_TABLE_ISA first. The
 * initialisers are generated from the op list, in its order: entry
 * `name` is k_<name>_f / _d, this ISA's kernel.
 */
#include "kernels_widened.inc"

/* The scalar table's from_euler is the loop over the core (isa_scalar.c). */
#ifdef LQ_KERNELS_FROM_EULER_CORE
#  define k_from_euler_f lq_ks_from_euler_f
#  define k_from_euler_d lq_ks_from_euler_d
#endif

#ifdef LQ_TABLE_CLEAR_UPPER
/* VEX- and EVEX-encoded ISAs: every table entry runs its kernel and then
 * vzeroupper, so that no call returns with the upper halves of the
 * vector registers in use. The compiler does not always emit it itself
 * (GCC 12 left it out of return paths of AVX-512 float to_euler and
 * double conj), and where it is missing every later legacy-SSE
 * instruction of the process (the scalar core, the SSE2 kernels, the
 * caller's own code) merges with that state: measured twice as slow on
 * an AVX-512 core until some code clears it.
 * tests/simd/test_upper_state.cpp checks every entry under every ISA. */
#  define LQ_LEAVE_void(call) \
      call;                   \
      _mm256_zeroupper();
#  define LQ_LEAVE_lq_status(call) \
      lq_status st_ = call;        \
      _mm256_zeroupper();          \
      return st_;
#  define LQ_KERNEL_LEAVE_F_(ret, name, params, args) \
      static ret k_##name##_f_leave params { LQ_LEAVE_##ret(k_##name##_f args) }
#  define LQ_KERNEL_LEAVE_D_(ret, name, params, args) \
      static ret k_##name##_d_leave params { LQ_LEAVE_##ret(k_##name##_d args) }
LQ_KERNEL_OPS_F(LQ_KERNEL_LEAVE_F_)
LQ_KERNEL_OPS_D(LQ_KERNEL_LEAVE_D_)
#  define LQ_KERNEL_INIT_K_F_(ret, name, params, args) k_##name##_f_leave,
#  define LQ_KERNEL_INIT_K_D_(ret, name, params, args) k_##name##_d_leave,
#else
#  define LQ_KERNEL_INIT_K_F_(ret, name, params, args) k_##name##_f,
#  define LQ_KERNEL_INIT_K_D_(ret, name, params, args) k_##name##_d,
#endif

const lq_kernels LQ_TABLE_NAME = {
    LQ_TABLE_ISA,
    {LQ_KERNEL_OPS_F(LQ_KERNEL_INIT_K_F_)},
    {LQ_KERNEL_OPS_D(LQ_KERNEL_INIT_K_D_)},
};
