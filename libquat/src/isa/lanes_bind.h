/*
 * lanes_bind.h — binds the precision-neutral lane names used by
 * kernels.inc (V, M, VW, VOP(name)) to the shim's float (lqf_*) or double
 * (lqd_*) set, after real.h has selected the precision. Included once per
 * precision pass, like real.h.
 */
#undef V
#undef M
#undef VW
#undef VOP
#undef VNT_ALIGN
#undef VQREC
#undef VREC4
#undef VREC3
#undef VM9
#undef VNEGIF
#undef VSTREAM

#if R_IS_FLOAT
#  define V lqf_v
#  define M lqf_m
#  define VW LQF_W
#  define VOP(name) lqf_##name
#  define VNT_ALIGN LQF_NT_ALIGN
#  ifdef LQF_QREC
#    define VQREC LQF_QREC
#  endif
#  ifdef LQF_REC4
#    define VREC4 1
#  endif
#  ifdef LQF_REC3
#    define VREC3 1
#  endif
#  ifdef LQF_M9
#    define VM9 1
#  endif
#  ifdef LQF_NEGIF
#    define VNEGIF 1
#  endif
#  ifdef LQF_STREAM
#    define VSTREAM 1
#  endif
#else
#  define V lqd_v
#  define M lqd_m
#  define VW LQD_W
#  define VOP(name) lqd_##name
#  define VNT_ALIGN LQD_NT_ALIGN
#  ifdef LQD_QREC
#    define VQREC LQD_QREC
#  endif
#  ifdef LQD_REC4
#    define VREC4 1
#  endif
#  ifdef LQD_M9
#    define VM9 1
#  endif
#  ifdef LQD_NEGIF
#    define VNEGIF 1
#  endif
#  ifdef LQD_STREAM
#    define VSTREAM 1
#  endif
#endif
