// Depth and difference images of a comparison, as PNG files (libpng).
//
// Each image is one row of views side by side: view k occupies columns
// [k·R, (k+1)·R) of an image R pixels high (R = the grid resolution), in
// the order of RayGrid::views; pixel (row, col) of a tile is ray (row, col)
// of that view, row 0 at the top (the view's +up side).
//   a.png, b.png  8-bit grey depth: black = miss, bright = near; the same
//                 mapping for both (hit distance radius → 255, 3·radius → 40)
//   diff.png      8-bit RGB: black both miss; dim grey depth where the rays
//                 agree; red hit/miss; yellow different triangle; magenta
//                 distance beyond the tolerance
#pragma once

#include "verify/ray_grid.h"
#include "verify/trace.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace lqverify {

class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImagePaths {
    std::string a, b, diff;
    bool empty() const { return a.empty(); }
};

// Writes an 8-bit PNG of `channels` (1 grey, 3 RGB) interleaved samples,
// rows top to bottom. Throws ImageError naming the file on any failure.
void write_png(const std::string& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels);

// Writes a.png, b.png and diff.png into `dir` (created with its parents
// when missing). `tolerance_abs` is the distance tolerance in scene units.
// Throws ImageError when the directory cannot be created or a file
// cannot be written.
ImagePaths write_comparison_images(const std::string& dir, const RayGrid& grid, const Hits& a, const Hits& b,
                                   double tolerance_abs);

}  // namespace lqverify
