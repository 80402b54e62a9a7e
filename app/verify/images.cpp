#include "verify/images.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace lqverify {

namespace {

// Everything libpng touches lives here, free of C++ objects with
// destructors, because libpng reports errors by longjmp.
const char* write_png_c(FILE* file, int width, int height, int channels, const std::uint8_t* pixels)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png)
        return "cannot create a PNG writer";
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return "cannot create PNG info";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return "libpng failed while writing";
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8,
                 channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const std::size_t stride = std::size_t(width) * std::size_t(channels);
    for (int row = 0; row < height; ++row)
        png_write_row(png, pixels + std::size_t(row) * stride);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return nullptr;
}

std::uint8_t depth_grey(float t, double radius)
{
    if (!std::isfinite(t))
        return 0;
    double f = (3.0 * radius - double(t)) / (2.0 * radius);  // 1 at the front of the sphere
    f = f < 0 ? 0 : (f > 1 ? 1 : f);
    return std::uint8_t(40.0 + 215.0 * f + 0.5);
}

// Column in the side-by-side image of ray `index`; rows run top to bottom
// while grid rows run along +up, so the row is flipped.
void pixel_of(const RayGrid& grid, std::size_t index, std::size_t& x, std::size_t& y)
{
    const std::size_t r = std::size_t(grid.resolution);
    const std::size_t view = index / (r * r);
    const std::size_t in_view = index % (r * r);
    y = r - 1 - in_view / r;
    x = view * r + in_view % r;
}

}  // namespace

void write_png(const std::string& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels)
{
    if (width < 1 || height < 1 || (channels != 1 && channels != 3) ||
        pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw ImageError("cannot write " + path + ": bad image dimensions");
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        throw ImageError("cannot write " + path + ": " + std::strerror(errno));
    const char* error = write_png_c(file, width, height, channels, pixels.data());
    const bool closed = std::fclose(file) == 0;
    if (error)
        throw ImageError("cannot write " + path + ": " + error);
    if (!closed)
        throw ImageError("cannot write " + path + ": " + std::strerror(errno));
}

ImagePaths write_comparison_images(const std::string& dir, const RayGrid& grid, const Hits& a, const Hits& b,
                                   double tolerance_abs)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw ImageError("cannot create the image directory " + dir + (ec ? ": " + ec.message() : ""));
    const std::size_t r = std::size_t(grid.resolution);
    const std::size_t width = r * grid.views.size(), height = r;
    if (width > 0x7FFFFFFF)
        throw ImageError("the images would be too wide: use fewer views");
    std::vector<std::uint8_t> ga(width * height), gb(width * height), diff(width * height * 3);
    const std::size_t n = grid.ray_count();
    for (std::size_t i = 0; i < n && i < a.size() && i < b.size(); ++i) {
        std::size_t x, y;
        pixel_of(grid, i, x, y);
        const std::size_t p = y * width + x;
        ga[p] = depth_grey(a.t[i], grid.radius);
        gb[p] = depth_grey(b.t[i], grid.radius);
        const bool ha = a.prim[i] != kNoHit, hb = b.prim[i] != kNoHit;
        std::uint8_t rgb[3] = {0, 0, 0};
        if (ha != hb) {
            rgb[0] = 255;
        } else if (ha && a.prim[i] != b.prim[i]) {
            rgb[0] = 255;
            rgb[1] = 255;
        } else if (ha && !(std::fabs(double(a.t[i]) - double(b.t[i])) <= tolerance_abs)) {
            rgb[0] = 255;
            rgb[2] = 255;
        } else if (ha) {
            rgb[0] = rgb[1] = rgb[2] = std::uint8_t(ga[p] / 3);
        }
        std::memcpy(&diff[3 * p], rgb, 3);
    }
    const std::filesystem::path base(dir);
    ImagePaths paths{(base / "a.png").string(), (base / "b.png").string(), (base / "diff.png").string()};
    write_png(paths.a, int(width), int(height), 1, ga);
    write_png(paths.b, int(width), int(height), 1, gb);
    write_png(paths.diff, int(width), int(height), 3, diff);
    return paths;
}

}  // namespace lqverify
