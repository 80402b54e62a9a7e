/* consumer.c — a program built against the INSTALLED libquat (through
 * pkg-config and through find_package), the way a user of libquat-dev
 * builds one. Checks hand-computed results, so a broken or mismatched
 * library makes it exit non-zero:
 *   - the header and the linked library agree on the version;
 *   - q = 90 degrees about z turns (1, 0, 0) into (0, 1, 0);
 *   - the batch path (dispatched SIMD kernels, with a tail) rotates
 *     (x, y, z) into (-y, x, z) and matches its scalar definition exactly
 *     (batch.h: lq_mat3d_mul_vec3(lq_quatd_to_mat3(q), v), bit for bit
 *     under every ISA).
 * Prints one line naming the version and the active ISA. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <libquat/libquat.h>

#define N_VECTORS 37 /* not a multiple of any SIMD width: exercises the tail */

static int near(double a, double b)
{
    return fabs(a - b) <= 1e-12;
}

int main(void)
{
    const double half_pi = 1.5707963267948966;
    const lq_vec3d z_axis = {0.0, 0.0, 1.0};
    const lq_vec3d x_unit = {1.0, 0.0, 0.0};
    double v[3 * N_VECTORS], out[3 * N_VECTORS];
    lq_quatd q;
    lq_vec3d r;
    lq_status st;
    int i, failures = 0;

    if (strcmp(lq_version_string(), LIBQUAT_VERSION_STRING) != 0 ||
        lq_version_number() != LIBQUAT_VERSION_NUMBER) {
        fprintf(stderr, "version mismatch: headers %s, library %s\n", LIBQUAT_VERSION_STRING,
                lq_version_string());
        return 1;
    }

    q = lq_quatd_from_axis_angle(z_axis, half_pi);
    r = lq_quatd_rotate(q, x_unit);
    if (!near(r.x, 0.0) || !near(r.y, 1.0) || !near(r.z, 0.0)) {
        fprintf(stderr, "rotate: (1,0,0) by 90 deg about z gave (%g, %g, %g), expected (0, 1, 0)\n",
                r.x, r.y, r.z);
        return 1;
    }

    for (i = 0; i < N_VECTORS; ++i) {
        v[3 * i + 0] = 0.25 * i - 3.0;
        v[3 * i + 1] = 1.0 - 0.125 * i;
        v[3 * i + 2] = 0.5 * i;
    }
    st = lq_batchd_rotate(q, v, 0, out, 0, N_VECTORS);
    if (st != LQ_OK) {
        fprintf(stderr, "lq_batchd_rotate failed: %s\n", lq_status_message(st));
        return 1;
    }
    for (i = 0; i < N_VECTORS; ++i) {
        const lq_vec3d in = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
        const lq_vec3d s = lq_mat3d_mul_vec3(lq_quatd_to_mat3(q), in);
        const double *b = out + 3 * i;
        if (!near(b[0], -in.y) || !near(b[1], in.x) || !near(b[2], in.z)) {
            fprintf(stderr, "batch vector %d: (%g, %g, %g), expected (%g, %g, %g)\n", i, b[0], b[1],
                    b[2], -in.y, in.x, in.z);
            ++failures;
        }
        if (b[0] != s.x || b[1] != s.y || b[2] != s.z) {
            fprintf(stderr, "batch vector %d differs from lq_mat3d_mul_vec3(lq_quatd_to_mat3(q), v) under ISA %s\n", i,
                    lq_isa_name(lq_isa_active()));
            ++failures;
        }
    }
    if (failures != 0)
        return 1;

    printf("libquat %s consumer ok (batch ISA %s)\n", lq_version_string(), lq_isa_name(lq_isa_active()));
    return 0;
}
