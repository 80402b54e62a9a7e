/* isa_active.c — prints the instruction set the installed library's
 * batch functions chose on this machine, as "<active> <supported-mask>".
 * A batch call comes first because the first use is what resolves it
 * (dispatch.h). */
#include <stdio.h>

#include <libquat/libquat.h>

int main(void)
{
    const float v[3] = {1.0f, 0.0f, 0.0f};
    float out[3];
    if (lq_batchf_rotate(lq_quatf_identity(), v, 0, out, 0, 1) != LQ_OK) {
        fprintf(stderr, "lq_batchf_rotate failed\n");
        return 1;
    }
    printf("%s %u\n", lq_isa_name(lq_isa_active()), lq_isa_supported());
    return 0;
}
