// Rotating mesh vertices through libquat, by each of the paths the checks
// compare. Every path rotates about `center` (the centre of the mesh's
// bounding box, so the rotated mesh stays inside the bounding sphere the
// ray grid covers): v' = center + R (v − center).
#pragma once

#include <libquat/libquat.h>

#include <string>
#include <vector>

namespace lqverify {

enum class RotationPath {
    BatchDouble,   // lq_batchd_rotate over the whole array (double), the default
    BatchFloat,    // lq_batchf_rotate (float)
    ScalarDouble,  // lq_quatd_rotate per vertex (the scalar core)
    ScalarFloat,   // lq_quatf_rotate per vertex (the scalar core, float)
    // lq_quat?_to_mat3 once, lq_mat3?_mul_vec3 per vertex: the scalar
    // core's definition of the batch rotate (batch.h), which every ISA
    // must match bit for bit.
    CoreMatrixDouble,
    CoreMatrixFloat,
    Matrix         // lq_quatd_to_mat3, then a plain M·v per vertex (double)
};

const char* rotation_path_name(RotationPath path);

// positions: x, y, z per vertex. q is used as given (normalise it first:
// the batch and scalar functions do not). Float paths subtract and add the
// centre in float; double paths compute in double and round once. Throws
// std::runtime_error when a libquat batch call returns an error status.
std::vector<float> rotate_positions(const std::vector<float>& positions, lq_vec3d center, lq_quatd q,
                                    RotationPath path);

// v' = center + M (v − center) in double: the matrix path for any 3×3
// matrix (the checks feed it the paper's printed matrices).
std::vector<float> transform_positions(const std::vector<float>& positions, lq_vec3d center, const lq_mat3d& m);

// Largest |a_i − b_i| over two position arrays of equal size (∞ for
// different sizes).
double max_abs_difference(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace lqverify
