// Rotations typed by a person: every form a user has, parsed into a unit
// quaternion (double), with a message saying exactly what is wrong.
//
// Grammar (case-insensitive keywords, spaces allowed around separators):
//   quat:w,x,y,z            any non-zero quaternion, normalised; (w,x,y,z) order
//   axis:x,y,z,angle        axis (any non-zero length) and angle
//   rotvec:x,y,z            rotation vector (axis × angle), angle = its length
//   euler:CONV:a,b,c        CONV one of the 24 names ("xyz" extrinsic, "XYZ"
//                           intrinsic, case-sensitive), angles in sequence order
//   matrix:m00,m01,...,m22  nine numbers, row-major, must be a rotation:
//                           ‖MᵀM − I‖max ≤ 1e-6 and det > 0 (it is
//                           orthonormalised before conversion)
//   identity
// Angles are radians unless suffixed "deg" (or "°") or "rad": "90deg",
// "1.5708", "1.5708rad" (suffixes case-insensitive, spaces allowed before
// them). The angle of axis:, the three of euler: and the three components
// of rotvec: take suffixes; quat: and matrix: take plain numbers. A bare
// list of four numbers is read as quat:, of three as rotvec:, of nine as
// matrix:. "identity" may also be written "identity:" with nothing after.
// Numbers are C decimal numbers with '.' (whatever the process locale),
// optional sign and exponent; "nan", "inf" and overflowing values are
// refused as not finite.
#pragma once

#include <libquat/libquat.h>

#include <stdexcept>
#include <string>

namespace lqapp {

class RotationSyntaxError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Parses `text`; the result is unit with w >= 0 (for w = 0, the first
// non-zero of x, y, z positive). A quat: already unit to rounding (|q|²
// within 4 ε of 1) is kept as typed, others are normalised, so the text of
// format_rotation reads back bit for bit. Messages read `cannot read
// rotation "<text>": <problem>`. Throws RotationSyntaxError for:
// an unknown keyword, the wrong count of numbers, a number that does not
// parse or is not finite, a zero quaternion or zero axis, an unknown Euler
// convention, a matrix that is not a rotation (with its orthonormality
// error and determinant in the message).
lq_quatd parse_rotation(const std::string& text);

// Parses an Euler convention name ("xyz", "ZYX", ...). Throws
// RotationSyntaxError listing the valid names.
lq_euler parse_euler_convention(const std::string& name);

// Parses one angle with an optional unit suffix; returns radians
// (degrees as value / 180 · π, so "90deg" is exactly π/2). Throws
// RotationSyntaxError for anything else.
double parse_angle(const std::string& text);

// The canonical text of q for reports: "quat:w,x,y,z" with 17
// significant digits (%.17g style: trailing zeros dropped, so the identity
// is "quat:1,0,0,0"; independent of the locale), which
// parse_rotation reads back bit for bit for any unit q with w >= 0 (a
// parse_rotation result). Non-finite components print as "nan"/"inf",
// which parse_rotation refuses.
std::string format_rotation(lq_quatd q);

}  // namespace lqapp
