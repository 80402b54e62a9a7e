/*
 * peer_plainc.inc — the "plain C loop" peer: the obvious scalar formula
 * written by hand, compiled once per precision by peer_plainc.c against
 * T (the real type), SFX(name) (name_f / name_d) and the libm names below.
 * Quaternions w, x, y, z; matrices row-major. Arrays are restrict: a C
 * programmer writing a loop for speed says that inputs and outputs do not
 * overlap, which is what lets the compiler vectorise it.
 */

/* t = 2 (u × v), v' = v + w t + u × t: the textbook expansion of q v q̄
 * for a unit q (e.g. Rodrigues' formula in quaternion form). */
static void SFX(rotate)(const T *restrict q, const T *restrict v, T *restrict out, size_t n)
{
    T w = q[0], x = q[1], y = q[2], z = q[3];
    size_t i;
    for (i = 0; i < n; ++i) {
        T vx = v[3 * i], vy = v[3 * i + 1], vz = v[3 * i + 2];
        T tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
        out[3 * i] = vx + w * tx + (y * tz - z * ty);
        out[3 * i + 1] = vy + w * ty + (z * tx - x * tz);
        out[3 * i + 2] = vz + w * tz + (x * ty - y * tx);
    }
}

/* SoA: the loop takes its arrays as restrict parameters (the form the
 * compiler honours for vectorising). */
static void SFX(rotate_soa_loop)(T w, T x, T y, T z, const T *restrict vxs, const T *restrict vys,
                                 const T *restrict vzs, T *restrict ox, T *restrict oy, T *restrict oz, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T vx = vxs[i], vy = vys[i], vz = vzs[i];
        T tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
        ox[i] = vx + w * tx + (y * tz - z * ty);
        oy[i] = vy + w * ty + (z * tx - x * tz);
        oz[i] = vz + w * tz + (x * ty - y * tx);
    }
}

static void SFX(rotate_soa)(const T *q, const T *const v[3], T *const out[3], size_t n)
{
    SFX(rotate_soa_loop)(q[0], q[1], q[2], q[3], v[0], v[1], v[2], out[0], out[1], out[2], n);
}

static void SFX(rotate_each)(const T *restrict q, const T *restrict v, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T w = q[4 * i], x = q[4 * i + 1], y = q[4 * i + 2], z = q[4 * i + 3];
        T vx = v[3 * i], vy = v[3 * i + 1], vz = v[3 * i + 2];
        T tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
        out[3 * i] = vx + w * tx + (y * tz - z * ty);
        out[3 * i + 1] = vy + w * ty + (z * tx - x * tz);
        out[3 * i + 2] = vz + w * tz + (x * ty - y * tx);
    }
}

/* Hamilton product, component form. */
static void SFX(mul)(const T *restrict a, const T *restrict b, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const T *p = a + 4 * i, *q = b + 4 * i;
        T *o = out + 4 * i;
        T w = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
        T x = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
        T y = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
        T z = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
        o[0] = w;
        o[1] = x;
        o[2] = y;
        o[3] = z;
    }
}

static void SFX(mul_soa_loop)(const T *restrict aw, const T *restrict ax, const T *restrict ay,
                              const T *restrict az, const T *restrict bw, const T *restrict bx,
                              const T *restrict by, const T *restrict bz, T *restrict ow, T *restrict ox,
                              T *restrict oy, T *restrict oz, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T w = aw[i] * bw[i] - ax[i] * bx[i] - ay[i] * by[i] - az[i] * bz[i];
        T x = aw[i] * bx[i] + ax[i] * bw[i] + ay[i] * bz[i] - az[i] * by[i];
        T y = aw[i] * by[i] - ax[i] * bz[i] + ay[i] * bw[i] + az[i] * bx[i];
        T z = aw[i] * bz[i] + ax[i] * by[i] - ay[i] * bx[i] + az[i] * bw[i];
        ow[i] = w;
        ox[i] = x;
        oy[i] = y;
        oz[i] = z;
    }
}

static void SFX(mul_soa)(const T *const a[4], const T *const b[4], T *const out[4], size_t n)
{
    SFX(mul_soa_loop)(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], out[0], out[1], out[2], out[3], n);
}

static void SFX(normalize)(const T *restrict q, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const T *p = q + 4 * i;
        T inv = 1 / SQRT(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
        out[4 * i] = p[0] * inv;
        out[4 * i + 1] = p[1] * inv;
        out[4 * i + 2] = p[2] * inv;
        out[4 * i + 3] = p[3] * inv;
    }
}

/* Shoemake 1985 with the usual shortest-path flip and a linear fallback
 * for nearly equal inputs. */
static void SFX(slerp1)(const T *a, const T *b, T t, T *o)
{
    T c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    T sgn = 1, ka, kb;
    if (c < 0) {
        c = -c;
        sgn = -1;
    }
    if (c > (T)0.9995) {
        ka = 1 - t;
        kb = t;
    } else {
        T theta = ACOS(c), s = SIN(theta);
        ka = SIN((1 - t) * theta) / s;
        kb = SIN(t * theta) / s;
    }
    kb *= sgn;
    o[0] = ka * a[0] + kb * b[0];
    o[1] = ka * a[1] + kb * b[1];
    o[2] = ka * a[2] + kb * b[2];
    o[3] = ka * a[3] + kb * b[3];
    if (c > (T)0.9995) {
        T inv = 1 / SQRT(o[0] * o[0] + o[1] * o[1] + o[2] * o[2] + o[3] * o[3]);
        o[0] *= inv;
        o[1] *= inv;
        o[2] *= inv;
        o[3] *= inv;
    }
}

static void SFX(slerp)(const T *a, const T *b, const T *t, T *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        SFX(slerp1)(a + 4 * i, b + 4 * i, t[i], out + 4 * i);
}

static void SFX(nlerp)(const T *restrict a, const T *restrict b, const T *restrict t, T *restrict out,
                       size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const T *p = a + 4 * i, *q = b + 4 * i;
        T c = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
        T ka = 1 - t[i], kb = c < 0 ? -t[i] : t[i];
        T w = ka * p[0] + kb * q[0], x = ka * p[1] + kb * q[1];
        T y = ka * p[2] + kb * q[2], z = ka * p[3] + kb * q[3];
        T inv = 1 / SQRT(w * w + x * x + y * y + z * z);
        out[4 * i] = w * inv;
        out[4 * i + 1] = x * inv;
        out[4 * i + 2] = y * inv;
        out[4 * i + 3] = z * inv;
    }
}

/* Binary search for the segment, then slerp on it. */
static void SFX(sample_track)(const T *key_times, const T *keys, size_t n_keys, const T *times, T *out,
                              size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T t = times[i], u;
        size_t lo = 0, hi = n_keys - 1;
        if (t <= key_times[0]) {
            hi = 1;
        } else if (t >= key_times[n_keys - 1]) {
            lo = n_keys - 2;
        } else {
            while (hi - lo > 1) {
                size_t mid = (lo + hi) / 2;
                if (key_times[mid] <= t)
                    lo = mid;
                else
                    hi = mid;
            }
        }
        hi = lo + 1;
        u = (t - key_times[lo]) / (key_times[hi] - key_times[lo]);
        u = u < 0 ? 0 : (u > 1 ? 1 : u);
        SFX(slerp1)(keys + 4 * lo, keys + 4 * hi, u, out + 4 * i);
    }
}

/* The unit-quaternion matrix (Miller 2006, §4): products of 2x, 2y, 2z. */
static void SFX(to_mat3)(const T *restrict q, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T w = q[4 * i], x = q[4 * i + 1], y = q[4 * i + 2], z = q[4 * i + 3];
        T x2 = x + x, y2 = y + y, z2 = z + z;
        T xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2;
        T wx = w * x2, wy = w * y2, wz = w * z2;
        T *m = out + 9 * i;
        m[0] = 1 - (yy + zz);
        m[1] = xy - wz;
        m[2] = xz + wy;
        m[3] = xy + wz;
        m[4] = 1 - (xx + zz);
        m[5] = yz - wx;
        m[6] = xz - wy;
        m[7] = yz + wx;
        m[8] = 1 - (xx + yy);
    }
}

/* The common "trace, else largest diagonal" method (Shoemake's
 * Graphics Gems version). */
static void SFX(mat3_to_quat)(const T *mats, T *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const T *m = mats + 9 * i;
        T *q = out + 4 * i;
        T tr = m[0] + m[4] + m[8], s;
        if (tr > 0) {
            s = SQRT(tr + 1) * 2;
            q[0] = (T)0.25 * s;
            q[1] = (m[7] - m[5]) / s;
            q[2] = (m[2] - m[6]) / s;
            q[3] = (m[3] - m[1]) / s;
        } else if (m[0] > m[4] && m[0] > m[8]) {
            s = SQRT(1 + m[0] - m[4] - m[8]) * 2;
            q[0] = (m[7] - m[5]) / s;
            q[1] = (T)0.25 * s;
            q[2] = (m[1] + m[3]) / s;
            q[3] = (m[2] + m[6]) / s;
        } else if (m[4] > m[8]) {
            s = SQRT(1 + m[4] - m[0] - m[8]) * 2;
            q[0] = (m[2] - m[6]) / s;
            q[1] = (m[1] + m[3]) / s;
            q[2] = (T)0.25 * s;
            q[3] = (m[5] + m[7]) / s;
        } else {
            s = SQRT(1 + m[8] - m[0] - m[4]) * 2;
            q[0] = (m[3] - m[1]) / s;
            q[1] = (m[2] + m[6]) / s;
            q[2] = (m[5] + m[7]) / s;
            q[3] = (T)0.25 * s;
        }
    }
}

/* Extrinsic x, y, z (q = qz qy qx) from the half-angle products. */
static void SFX(from_euler)(const T *restrict angles, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const T *a = angles + 3 * i;
        T cx = COS(a[0] * (T)0.5), sx = SIN(a[0] * (T)0.5);
        T cy = COS(a[1] * (T)0.5), sy = SIN(a[1] * (T)0.5);
        T cz = COS(a[2] * (T)0.5), sz = SIN(a[2] * (T)0.5);
        out[4 * i] = cx * cy * cz + sx * sy * sz;
        out[4 * i + 1] = sx * cy * cz - cx * sy * sz;
        out[4 * i + 2] = cx * sy * cz + sx * cy * sz;
        out[4 * i + 3] = cx * cy * sz - sx * sy * cz;
    }
}

/* Extrinsic x, y, z angles of R = Rz(c) Ry(b) Rx(a): b = −asin(R20),
 * a = atan2(R21, R22), c = atan2(R10, R00), from the quaternion's
 * matrix entries. */
static void SFX(to_euler)(const T *restrict q, T *restrict angles, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T w = q[4 * i], x = q[4 * i + 1], y = q[4 * i + 2], z = q[4 * i + 3];
        T r20 = 2 * (x * z - w * y);
        T r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
        T r10 = 2 * (x * y + w * z), r00 = 1 - 2 * (y * y + z * z);
        r20 = r20 > 1 ? 1 : (r20 < -1 ? -1 : r20);
        angles[3 * i] = ATAN2(r21, r22);
        angles[3 * i + 1] = -ASIN(r20);
        angles[3 * i + 2] = ATAN2(r10, r00);
    }
}

/* Affine transform, row-major [R t; 0 1]. */
static void SFX(transform_points)(const T *restrict m, const T *restrict p, T *restrict out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        T x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
        out[3 * i] = m[0] * x + m[1] * y + m[2] * z + m[3];
        out[3 * i + 1] = m[4] * x + m[5] * y + m[6] * z + m[7];
        out[3 * i + 2] = m[8] * x + m[9] * y + m[10] * z + m[11];
    }
}

static const TABLE SFX(table) = {
    LQ_PEER_NAME("c-loop"), 0, 0, LQ_BENCH_EULER_EXTRINSIC_XYZ, LQ_BENCH_EULER_EXTRINSIC_XYZ,
    SFX(rotate), SFX(rotate_soa), SFX(rotate_each), SFX(mul), SFX(mul_soa), SFX(normalize), SFX(slerp),
    SFX(nlerp), SFX(sample_track), SFX(to_mat3), SFX(mat3_to_quat), SFX(from_euler), SFX(to_euler),
    SFX(transform_points),
};
