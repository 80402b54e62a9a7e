// Mesh files: round trips through every format, small hand-written files
// with known triangulations, and every malformed case (each must throw a
// MeshError naming the file, never crash, never return a partial mesh).
#include "common/builtin_meshes.h"
#include "common/mesh_io.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

using lqapp::LoadOptions;
using lqapp::Mesh;
using lqapp::MeshError;
using lqapp::MeshFormat;
using lqapp::load_mesh;
using lqapp::save_mesh;
using lqapp::test::TempDir;

namespace {

// load_mesh must throw a MeshError whose message starts with the path and
// contains `fragment`.
void expect_load_error(const std::string& path, const std::string& fragment, const LoadOptions& options = {})
{
    try {
        const Mesh m = load_mesh(path, options);
        ADD_FAILURE() << path << " loaded (" << m.triangle_count() << " triangles) but should not have";
    } catch (const MeshError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << "message does not start with the path: " << msg;
        EXPECT_NE(msg.find(fragment), std::string::npos) << "message \"" << msg << "\" lacks \"" << fragment << "\"";
    } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": not a MeshError: " << e.what();
    }
}

void put_u32(std::string& s, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_f32(std::string& s, float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put_u32(s, u);
}

// A binary STL of the given triangles (9 floats each), with a header text
// and an optional lie about the count.
std::string binary_stl(const std::vector<std::array<float, 9>>& tris, const std::string& header = "libquat test",
                       std::uint32_t count_override = 0)
{
    std::string s = header;
    s.resize(80, ' ');
    put_u32(s, count_override ? count_override : static_cast<std::uint32_t>(tris.size()));
    for (const auto& t : tris) {
        for (int k = 0; k < 3; ++k)
            put_f32(s, 0.0f);  // normal (ignored)
        for (float c : t)
            put_f32(s, c);
        s += std::string(2, '\0');
    }
    return s;
}

// A binary little-endian PLY: float x y z, uchar/int face lists.
std::string binary_ply(const std::vector<std::array<float, 3>>& v, const std::vector<std::vector<std::int32_t>>& f,
                       std::size_t declared_faces = 0, bool big_endian = false)
{
    std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex " + std::to_string(v.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(declared_faces ? declared_faces : f.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](std::uint32_t u) {
        if (big_endian)
            u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
        put_u32(s, u);
    };
    for (const auto& p : v)
        for (float c : p) {
            std::uint32_t u;
            std::memcpy(&u, &c, 4);
            put(u);
        }
    for (const auto& face : f) {
        s.push_back(static_cast<char>(face.size()));
        for (auto i : face)
            put(static_cast<std::uint32_t>(i));
    }
    return s;
}

const std::vector<std::array<float, 3>> kTetraV = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::vector<std::int32_t>> kTetraF = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string ascii_off(const std::string& vertex3 = "0 0 1", const std::string& counts = "4 4 0",
                      const std::string& last_face = "3 1 2 3")
{
    return "OFF\n" + counts + "\n0 0 0\n1 0 0\n0 1 0\n" + vertex3 + "\n3 0 2 1\n3 0 1 3\n3 0 3 2\n" + last_face + "\n";
}

std::string ascii_ply(const std::string& vertex3 = "0 0 1", const std::string& faces = "4",
                      const std::string& last_face = "3 1 2 3")
{
    return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face " + faces + "\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n" + vertex3 + "\n3 0 2 1\n3 0 1 3\n3 0 3 2\n" + last_face + "\n";
}

std::string ascii_obj(const std::string& vertex3 = "v 0 0 1", const std::string& last_face = "f 2 3 4")
{
    return "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\n" + vertex3 + "\nf 1 3 2\nf 1 2 4\nf 1 4 3\n" + last_face + "\n";
}

std::string ascii_stl(const std::string& last_coord = "0 0 1", bool complete = true)
{
    std::string s = "solid tetra\n";
    const char* tris[4][3] = {{"0 0 0", "0 1 0", "1 0 0"}, {"0 0 0", "1 0 0", "0 0 1"}, {"0 0 0", "0 0 1", "0 1 0"},
                              {"1 0 0", "0 1 0", "0 0 1"}};
    for (int t = 0; t < 4; ++t) {
        s += " facet normal 0 0 0\n  outer loop\n";
        for (int k = 0; k < 3; ++k)
            s += std::string("   vertex ") + (t == 3 && k == 2 ? last_coord : tris[t][k]) + "\n";
        s += "  endloop\n endfacet\n";
    }
    if (complete)
        s += "endsolid tetra\n";
    return s;
}

std::vector<std::array<float, 9>> tetra_triangles()
{
    std::vector<std::array<float, 9>> out;
    for (const auto& f : kTetraF) {
        std::array<float, 9> t{};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c)
                t[3 * k + c] = kTetraV[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])][static_cast<std::size_t>(c)];
        out.push_back(t);
    }
    return out;
}

std::vector<std::array<float, 3>> sorted_positions(const Mesh& m)
{
    std::vector<std::array<float, 3>> p;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
        p.push_back({m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]});
    std::sort(p.begin(), p.end());
    return p;
}

// Every triangle of `b` as a set of corner positions, sorted.
std::vector<std::array<float, 9>> triangle_corners(const Mesh& m)
{
    std::vector<std::array<float, 9>> out;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        std::array<std::array<float, 3>, 3> c;
        for (int k = 0; k < 3; ++k) {
            const auto v = m.triangles[3 * t + static_cast<std::size_t>(k)];
            c[static_cast<std::size_t>(k)] = {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
        }
        // Rotate so the smallest corner is first: keeps the winding.
        const auto first = std::min_element(c.begin(), c.end()) - c.begin();
        std::rotate(c.begin(), c.begin() + first, c.end());
        std::array<float, 9> flat;
        for (int k = 0; k < 9; ++k)
            flat[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k / 3)][static_cast<std::size_t>(k % 3)];
        out.push_back(flat);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

// ---- round trips ------------------------------------------------------------

struct RoundTrip {
    const char* ext;
    bool binary;
};

// Without it gtest prints the parameter's raw bytes, padding included
// (uninitialised memory to valgrind).
void PrintTo(const RoundTrip& r, std::ostream* os) { *os << r.ext << (r.binary ? " binary" : " ascii"); }

class MeshRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(MeshRoundTrip, PreservesTrianglesAndCoordinates)
{
    TempDir dir;
    const Mesh original = lqapp::builtin_mesh("sphere", 1);
    const std::string path = dir.path(std::string("sphere") + GetParam().ext);
    save_mesh(original, path, GetParam().binary);
    const Mesh back = load_mesh(path);
    EXPECT_EQ(back.name, std::string("sphere") + GetParam().ext);
    ASSERT_EQ(back.triangle_count(), original.triangle_count());
    ASSERT_EQ(back.vertex_count(), original.vertex_count());
    EXPECT_EQ(lqapp::validate(back), "");
    // STL has no shared vertices (they are merged by position on reading),
    // so compare geometry as sets; the indexed formats keep vertex order.
    const std::string ext = GetParam().ext;
    if (ext == ".obj") {
        // OpenMesh writes OBJ coordinates in fixed notation with 9 decimals.
        ASSERT_EQ(back.positions.size(), original.positions.size());
        for (std::size_t i = 0; i < back.positions.size(); ++i)
            ASSERT_NEAR(back.positions[i], original.positions[i], 1e-9) << "coordinate " << i;
    } else {
        EXPECT_EQ(sorted_positions(back), sorted_positions(original));
        EXPECT_EQ(triangle_corners(back), triangle_corners(original));
    }
    if (ext != ".stl") {
        if (ext != ".obj") {
            EXPECT_EQ(back.positions, original.positions);
        }
        EXPECT_EQ(back.triangles, original.triangles);
    }
    ASSERT_EQ(back.normals.size(), back.positions.size());
}

INSTANTIATE_TEST_SUITE_P(AllFormats, MeshRoundTrip,
                         ::testing::Values(RoundTrip{".obj", false}, RoundTrip{".off", false},
                                           RoundTrip{".ply", false}, RoundTrip{".ply", true},
                                           RoundTrip{".stl", false}, RoundTrip{".stl", true}),
                         [](const auto& info) {
                             return std::string(info.param.ext + 1) + (info.param.binary ? "_binary" : "_ascii");
                         });

TEST(MeshIo, SavedBinaryFilesAreBinary)
{
    TempDir dir;
    const Mesh m = lqapp::builtin_mesh("torus", 1);
    save_mesh(m, dir.path("t.stl"), true);
    save_mesh(m, dir.path("t.ply"), true);
    const std::string stl = lqapp::test::read_file(dir.path("t.stl"));
    EXPECT_EQ(stl.size(), 84 + 50 * m.triangle_count());
    EXPECT_NE(lqapp::test::read_file(dir.path("t.ply")).find("binary_little_endian"), std::string::npos);
}

TEST(MeshIo, SaveRejectsBadInput)
{
    TempDir dir;
    Mesh empty;
    EXPECT_THROW(save_mesh(empty, dir.path("e.obj")), MeshError);
    EXPECT_THROW(save_mesh(lqapp::builtin_mesh("book"), dir.path("b.xyz")), MeshError);
    EXPECT_THROW(save_mesh(lqapp::builtin_mesh("book"), dir.path("missing-dir/b.obj")), MeshError);
}

// ---- hand-written files -----------------------------------------------------

TEST(MeshIo, ObjQuadBecomesTwoTriangles)
{
    TempDir dir;
    const auto path = dir.write("quad.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const Mesh m = load_mesh(path);
    ASSERT_EQ(m.vertex_count(), 4u);
    ASSERT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0}));
    // Counter-clockwise seen from +z: every normal is +z.
    for (std::size_t v = 0; v < 4; ++v) {
        EXPECT_FLOAT_EQ(m.normals[3 * v + 2], 1.0f);
        EXPECT_FLOAT_EQ(m.normals[3 * v], 0.0f);
    }
    EXPECT_EQ(m.name, "quad.obj");
}

TEST(MeshIo, ObjSlashesNegativeIndicesAndComments)
{
    TempDir dir;
    const auto path = dir.write("q.OBJ", "# comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nvt 0 0\n"
                                         "f 1/1/1 2/1/1 3/1/1\nf -3//1 -1//1 -2//1 # reversed\n");
    const Mesh m = load_mesh(path);
    ASSERT_EQ(m.triangle_count(), 2u);
}

TEST(MeshIo, OffPentagonBecomesThreeTriangles)
{
    TempDir dir;
    const auto path =
        dir.write("pentagon.off", "OFF\n# a pentagon\n5 1 0\n1 0 0\n0.3 0.95 0\n-0.8 0.6 0\n-0.8 -0.6 0\n0.3 -0.95 0\n"
                                  "5 0 1 2 3 4\n");
    const Mesh m = load_mesh(path);
    ASSERT_EQ(m.vertex_count(), 5u);
    ASSERT_EQ(m.triangle_count(), 3u);
    EXPECT_EQ(m.triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_FLOAT_EQ(m.positions[3], 0.3f);
    EXPECT_FLOAT_EQ(m.positions[4], 0.95f);
}

TEST(MeshIo, HandWrittenTetrahedronInEveryFormat)
{
    TempDir dir;
    const std::vector<std::string> paths = {
        dir.write("t.off", ascii_off()),           dir.write("t.ply", ascii_ply()),
        dir.write("tb.ply", binary_ply(kTetraV, kTetraF)), dir.write("t.obj", ascii_obj()),
        dir.write("t.stl", ascii_stl()),           dir.write("tb.stl", binary_stl(tetra_triangles())),
        // A binary STL whose header starts with "solid", as many exporters write.
        dir.write("ts.stl", binary_stl(tetra_triangles(), "solid but binary"))};
    for (const auto& p : paths) {
        SCOPED_TRACE(p);
        const Mesh m = load_mesh(p);
        EXPECT_EQ(m.vertex_count(), 4u);
        EXPECT_EQ(m.triangle_count(), 4u);
        EXPECT_EQ(lqapp::validate(m), "");
        const auto b = lqapp::bounds_of(m);
        EXPECT_EQ(b.max.x, 1.0);
        EXPECT_EQ(b.max.y, 1.0);
        EXPECT_EQ(b.max.z, 1.0);
        EXPECT_EQ(b.min.x, 0.0);
    }
}

TEST(MeshIo, BigEndianPlyAndExtraPlyProperties)
{
    TempDir dir;
    auto v = kTetraV;
    v[1] = {1.5f, -0.25f, 3.0f};
    const Mesh be = load_mesh(dir.write("be.ply", binary_ply(v, kTetraF, 0, true)));
    ASSERT_EQ(be.vertex_count(), 4u);
    EXPECT_EQ(be.positions[3], 1.5f);
    EXPECT_EQ(be.positions[4], -0.25f);
    EXPECT_EQ(be.positions[5], 3.0f);
    EXPECT_EQ(be.triangle_count(), 4u);
    // Normals and colours per vertex, an extra element, and comments.
    const std::string ply =
        "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
        "property uchar green\nproperty uchar blue\nelement face 2\nproperty list uchar int vertex_indices\n"
        "element note 1\nproperty int value\nend_header\n"
        "0 0 0 0 0 1 255 0 0\n2 0 0 0 0 1 0 255 0\n2 1 0 0 0 1 0 0 255\n0 1 0 0 0 1 9 9 9\n"
        "3 0 1 2\n3 0 2 3\n7\n";
    const Mesh m = load_mesh(dir.write("extra.ply", ply));
    EXPECT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.triangle_count(), 2u);
    EXPECT_EQ(m.positions[3], 2.0f);
    // OpenMesh cannot read "nan" in any text property: refused by name.
    std::string odd = ply;
    odd.replace(odd.find("0 0 1 9 9 9"), 11, "0 0 nan 9 9 9");
    expect_load_error(dir.write("odd.ply", odd), "vertex 3: property nz: \"nan\" is not a finite float");
}

TEST(MeshIo, ExplicitFormatOverridesTheExtension)
{
    TempDir dir;
    const auto path = dir.write("tetra.mesh", ascii_off());
    LoadOptions o;
    o.format = MeshFormat::Off;
    EXPECT_EQ(load_mesh(path, o).triangle_count(), 4u);
    expect_load_error(path, "unknown extension \".mesh\"");
}

TEST(MeshIo, FormatFromPath)
{
    EXPECT_EQ(lqapp::format_from_path("a/b/c.OBJ"), MeshFormat::Obj);
    EXPECT_EQ(lqapp::format_from_path("x.off"), MeshFormat::Off);
    EXPECT_EQ(lqapp::format_from_path("x.Ply"), MeshFormat::Ply);
    EXPECT_EQ(lqapp::format_from_path("x.stl"), MeshFormat::Stl);
    EXPECT_EQ(lqapp::format_from_path("x.stl.gz"), MeshFormat::Auto);
    EXPECT_EQ(lqapp::format_from_path("noext"), MeshFormat::Auto);
    EXPECT_EQ(lqapp::format_from_path(""), MeshFormat::Auto);
}

// ---- malformed files ---------------------------------------------------------

TEST(MeshIoErrors, MissingFileAndDirectory)
{
    TempDir dir;
    expect_load_error(dir.path("nothing-here.obj"), "no such file");
    std::filesystem::create_directory(dir.path("folder.obj"));
    expect_load_error(dir.path("folder.obj"), "is a directory");
}

TEST(MeshIoErrors, UnreadableFile)
{
    TempDir dir;
    const auto path = dir.write("locked.off", ascii_off());
    std::filesystem::permissions(path, std::filesystem::perms::none);
    if (std::ifstream(path).good())
        GTEST_SKIP() << "running with permission to read any file (root)";
    expect_load_error(path, "cannot be opened for reading");
}

TEST(MeshIoErrors, UnknownExtension)
{
    TempDir dir;
    expect_load_error(dir.write("tetra.xyz", ascii_off()), "unknown extension \".xyz\"");
    expect_load_error(dir.write("tetra", ascii_off()), "has no extension");
}

TEST(MeshIoErrors, EmptyFileInEveryFormat)
{
    TempDir dir;
    for (const char* ext : {".obj", ".off", ".ply", ".stl"})
        expect_load_error(dir.write(std::string("empty") + ext, ""), "the file is empty");
}

TEST(MeshIoErrors, GarbageInEveryFormat)
{
    TempDir dir;
    std::string garbage;
    for (int i = 0; i < 500; ++i)
        garbage.push_back(static_cast<char>((i * 73 + 11) % 256));
    expect_load_error(dir.write("g.obj", garbage), "not a text file");
    expect_load_error(dir.write("g.off", garbage), "OFF header");
    expect_load_error(dir.write("g.ply", garbage), "PLY header");
    expect_load_error(dir.write("g.stl", garbage), "binary STL");
    // Text that is not a mesh.
    expect_load_error(dir.write("words.obj", "hello world\nthis is not a mesh\n"), "no faces");
    expect_load_error(dir.write("words.off", "hello world\n"), "OFF header");
    expect_load_error(dir.write("words.stl", "solid but nothing else"), "no facets");
}

TEST(MeshIoErrors, TruncatedInEveryFormat)
{
    TempDir dir;
    const std::string off = ascii_off(), ply = ascii_ply(), obj = ascii_obj(), stl = ascii_stl();
    const std::string plyb = binary_ply(kTetraV, kTetraF), stlb = binary_stl(tetra_triangles());
    expect_load_error(dir.write("t.off", off.substr(0, off.size() - 12)), "faces");
    expect_load_error(dir.write("t.ply", ply.substr(0, ply.size() - 12)), "faces");
    expect_load_error(dir.write("tb.ply", plyb.substr(0, plyb.size() - 7)), "faces");
    expect_load_error(dir.write("t.stl", stl.substr(0, stl.size() - 60)), "truncated");
    expect_load_error(dir.write("tb.stl", stlb.substr(0, stlb.size() - 30)), "declares 4 triangles");
    // OBJ has no counts: a cut inside a face or vertex line is what shows.
    expect_load_error(dir.write("face.obj", obj.substr(0, obj.size() - 3)), "at least 3 vertices");
    expect_load_error(dir.write("vert.obj", "v 0 0 0\nv 1 0 0\nv 1 1"), "missing or not a finite number");
    // Cut inside the header.
    expect_load_error(dir.write("h.ply", ply.substr(0, 40)), "end_header");
    expect_load_error(dir.write("h.off", "OFF\n4 4"), "count");
}

TEST(MeshIoErrors, HugeHeaderCounts)
{
    TempDir dir;
    expect_load_error(dir.write("huge.off", ascii_off("0 0 1", "4000000000 4 0")),
                      "header declares 4000000000 vertices but the file holds only");
    expect_load_error(dir.write("huge.ply", ascii_ply("0 0 1", "4000000000")),
                      "header declares 4000000000 faces but the file holds only");
    expect_load_error(dir.write("hugeb.ply", binary_ply(kTetraV, kTetraF, 4000000000u)),
                      "header declares 4000000000 faces");
    expect_load_error(dir.write("huge.stl", binary_stl(tetra_triangles(), "x", 4000000000u)),
                      "declares 4000000000 triangles");
    // Counts that do not fit in 64 bits, or are negative.
    expect_load_error(dir.write("over.off", ascii_off("0 0 1", "99999999999999999999999 4 0")), "count");
    expect_load_error(dir.write("neg.off", ascii_off("0 0 1", "-4 4 0")), "count");
}

TEST(MeshIoErrors, IndexOutOfRange)
{
    TempDir dir;
    expect_load_error(dir.write("i.obj", ascii_obj("v 0 0 1", "f 2 3 9")), "face uses vertex 9");
    expect_load_error(dir.write("z.obj", ascii_obj("v 0 0 1", "f 2 3 0")), "not a non-zero integer");
    expect_load_error(dir.write("n.obj", ascii_obj("v 0 0 1", "f 2 3 -7")), "before the first vertex");
    expect_load_error(dir.write("i.off", ascii_off("0 0 1", "4 4 0", "3 1 2 9")), "face 3 uses vertex 9 of 4");
    expect_load_error(dir.write("i.ply", ascii_ply("0 0 1", "4", "3 1 2 9")), "face 3 uses vertex 9 of 4");
    expect_load_error(dir.write("ib.ply", binary_ply(kTetraV, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 9}})),
                      "face 3 uses vertex 9 of 4");
    expect_load_error(dir.write("neg.ply", binary_ply(kTetraV, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, -1}})),
                      "face 3 uses vertex -1 of 4");
}

TEST(MeshIoErrors, NonFiniteCoordinates)
{
    TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    expect_load_error(dir.write("n.obj", ascii_obj("v 0 nan 1")), "finite");
    expect_load_error(dir.write("n.off", ascii_off("0 nan 1")), "finite");
    expect_load_error(dir.write("n.ply", ascii_ply("0 nan 1")), "finite");
    expect_load_error(dir.write("n.stl", ascii_stl("0 nan 1")), "finite");
    // Finite as doubles but not as floats (OpenMesh's >> float fails and
    // leaves the rest of the line unread), or not read whole by it.
    expect_load_error(dir.write("big.obj", ascii_obj("v 0 1e39 1")), "line 5: vertex coordinate \"1e39\"");
    expect_load_error(dir.write("big.off", ascii_off("0 1e39 1")), "vertex 3: coordinate \"1e39\"");
    expect_load_error(dir.write("big.ply", ascii_ply("0 1e39 1")), "vertex 3: property y: \"1e39\" is not a finite float");
    expect_load_error(dir.write("sign.obj", ascii_obj("v 0 +-1 1")), "vertex coordinate \"+-1\"");
    expect_load_error(dir.write("dots.off", ascii_off("0 1.5.3 1")), "coordinate \"1.5.3\"");
    // Integer-typed PLY values must be integers: >> int reads "3.5" as 3
    // and leaves ".5" for the next value.
    expect_load_error(dir.write("len.ply", ascii_ply("0 0 1", "4", "3.5 1 2 3")),
                      "face 3 (list length): \"3.5\" is not an integer (the property is uchar)");
    expect_load_error(dir.write("idx.ply", ascii_ply("0 0 1", "4", "3 1 2.0 3")),
                      "face 3: \"2.0\" is not an integer (the property is int)");
    auto v = kTetraV;
    v[3][1] = nan;
    expect_load_error(dir.write("nb.ply", binary_ply(v, kTetraF)), "not a finite number");
    v[3][1] = inf;
    expect_load_error(dir.write("ib.ply", binary_ply(v, kTetraF)), "not a finite number");
    auto t = tetra_triangles();
    t[3][8] = nan;
    expect_load_error(dir.write("nb.stl", binary_stl(t)), "non-finite");
}

TEST(MeshIoErrors, ZeroFaces)
{
    TempDir dir;
    expect_load_error(dir.write("z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
    expect_load_error(dir.write("z.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "at least one face");
    expect_load_error(dir.write("z.ply", ascii_ply("0 0 1", "0", "")), "at least one face");
    expect_load_error(dir.write("z.stl", binary_stl({})), "no triangles");
}

TEST(MeshIoErrors, LimitsExceeded)
{
    TempDir dir;
    LoadOptions few_vertices;
    few_vertices.max_vertices = 3;
    LoadOptions few_triangles;
    few_triangles.max_triangles = 3;
    const std::vector<std::string> paths = {dir.write("t.off", ascii_off()), dir.write("t.ply", ascii_ply()),
                                            dir.write("t.obj", ascii_obj()),
                                            dir.write("tb.ply", binary_ply(kTetraV, kTetraF))};
    for (const auto& p : paths) {
        expect_load_error(p, "more than the limit of 3", few_vertices);
        expect_load_error(p, "more than the limit of 3", few_triangles);
    }
    // STL holds triangles only; its vertex count is known after merging.
    const auto stl = dir.write("t.stl", ascii_stl());
    const auto stlb = dir.write("tb.stl", binary_stl(tetra_triangles()));
    for (const auto& p : {stl, stlb}) {
        expect_load_error(p, "more than the limit of 3", few_triangles);
        expect_load_error(p, "more than the limit of 3", few_vertices);
    }
    // A quad counts as two triangles against the limit.
    LoadOptions one;
    one.max_triangles = 1;
    expect_load_error(dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"), "limit", one);
    // At the limit is fine.
    LoadOptions exact;
    exact.max_vertices = 4;
    exact.max_triangles = 4;
    EXPECT_EQ(load_mesh(paths[0], exact).triangle_count(), 4u);
}

TEST(MeshIoErrors, MalformedHeaders)
{
    TempDir dir;
    expect_load_error(dir.write("b.off", "OFF BINARY\n" + std::string(40, '\1')), "binary OFF");
    expect_load_error(dir.write("f.ply", "ply\nformat weird 1.0\nend_header\n"), "unknown PLY format");
    expect_load_error(dir.write("p.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"), "before any element");
    expect_load_error(dir.write("nf.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n0\n0\n"),
                      "at least one face");
    expect_load_error(dir.write("t.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty quaternion x\nend_header\n"),
                      "malformed");
    expect_load_error(dir.write("s.stl", "sol"), "too short");
}

TEST(MeshIo, NonManifoldFacesAreKeptWithCopiedVertices)
{
    TempDir dir;
    // Three triangles on one edge: OpenMesh cannot join the third to the
    // others and adds it with copies of its vertices; nothing is dropped.
    const auto path = dir.write("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
    const Mesh m = load_mesh(path);
    EXPECT_EQ(m.triangle_count(), 3u);
    EXPECT_GT(m.vertex_count(), 5u);
    EXPECT_EQ(lqapp::validate(m), "");
    // The third triangle still has its corners where the file put them.
    const auto t = triangle_corners(m);
    EXPECT_NE(std::find(t.begin(), t.end(), std::array<float, 9>{0, 0, 0, 1, 0, 0, 0, 0, 1}), t.end())
        << "triangle (0 0 0) (1 0 0) (0 0 1) missing";
}

TEST(MeshIoErrors, EveryPrefixAndEveryByteFlipIsAnErrorOrAWholeMesh)
{
    // Cut each small file at every length and corrupt it at every byte: the
    // result is a MeshError naming the file, or (for harmless changes such
    // as a dropped final newline or a changed digit) a valid mesh with all
    // four faces — never a crash, a hang or a partial mesh.
    TempDir dir;
    const std::vector<std::pair<std::string, std::string>> files = {
        {"p.off", ascii_off()},
        {"p.ply", ascii_ply()},
        {"pb.ply", binary_ply(kTetraV, kTetraF)},
        {"p.obj", ascii_obj()},
        {"p.stl", ascii_stl()},
        {"pb.stl", binary_stl(tetra_triangles())}};
    for (const auto& file : files) {
        const std::string& name = file.first;
        const std::string& bytes = file.second;
        SCOPED_TRACE(name);
        const std::string path = dir.path(name);
        auto check = [&](const std::string& content, const std::string& what) {
            dir.write(name, content);
            try {
                const Mesh m = load_mesh(path);
                ASSERT_EQ(lqapp::validate(m), "") << what;
                // OBJ has no counts and ignores unknown statements, so a
                // file cut at a line end, or a damaged "f", is a smaller
                // valid mesh; every other format declares its counts.
                if (name == "p.obj") {
                    ASSERT_GE(m.triangle_count(), 1u) << what;
                    ASSERT_LE(m.triangle_count(), 4u) << what;
                } else {
                    ASSERT_EQ(m.triangle_count(), 4u) << what;
                }
            } catch (const MeshError& e) {
                ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << what << ": " << e.what();
            }
        };
        for (std::size_t n = 0; n < bytes.size(); ++n)
            check(bytes.substr(0, n), "prefix of " + std::to_string(n) + " bytes");
        // One replacement per position, cycling through NUL, a digit, a
        // sign, a blank and a high byte.
        const char replacements[] = {'\0', '9', '-', ' ', '\xff'};
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            std::string flipped = bytes;
            flipped[i] = replacements[i % 5];
            check(flipped, "byte " + std::to_string(i) + " set to " + std::to_string(static_cast<int>(flipped[i])));
        }
    }
}
