// The ASCII STL grammar of the pre-scan (mesh_prescan_stl.cpp): what
// OpenMesh's line reader gets right loads, everything else is a MeshError
// naming the file, the line and what was expected. The first cases are
// the byte-flipped files on which valgrind saw OpenMesh's reader use
// uninitialised coordinates before the grammar was this strict.
#include "common/mesh_io.h"
#include "temp_dir.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

using lqapp::Mesh;
using lqapp::MeshError;
using lqapp::load_mesh;
using lqapp::test::TempDir;

namespace {

// A tetrahedron, one statement per line; `corner` replaces the text of
// the vertex lines (t = facet 0..3, k = corner 0..2) when it matches.
std::string tetra(const std::string& facet_keyword = "facet normal", const std::string& after = "",
                  const std::string& line_end = "\n")
{
    const char* tris[4][3] = {{"0 0 0", "0 1 0", "1 0 0"}, {"0 0 0", "1 0 0", "0 0 1"}, {"0 0 0", "0 0 1", "0 1 0"},
                              {"1 0 0", "0 1 0", "0 0 1"}};
    std::string s = "solid tetra" + line_end;
    for (int t = 0; t < 4; ++t) {
        s += " " + facet_keyword + " 0 0 0" + line_end + "  outer loop" + line_end;
        for (int k = 0; k < 3; ++k)
            s += std::string("   vertex ") + tris[t][k] + line_end;
        s += "  endloop" + line_end + " endfacet" + line_end;
    }
    return s + "endsolid tetra" + line_end + after;
}

// Replaces the first occurrence of `from` in `s` by `to` (which must be there).
std::string with(std::string s, const std::string& from, const std::string& to)
{
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
        s.replace(at, from.size(), to);
    return s;
}

void expect_error(const std::string& path, const std::string& fragment)
{
    try {
        const Mesh m = load_mesh(path);
        ADD_FAILURE() << path << " loaded (" << m.triangle_count() << " triangles) but should not have";
    } catch (const MeshError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
        EXPECT_NE(msg.find(fragment), std::string::npos) << "message \"" << msg << "\" lacks \"" << fragment << "\"";
    }
}

}  // namespace

TEST(StlAscii, ValgrindFlaggedFlipsAreErrors)
{
    TempDir dir;
    const std::string good = tetra();
    // Byte 46 of the tetrahedron of test_mesh_io.cpp set to '9': "   vertex
    // 0 0 0" became " 9 vertex 0 0 0"; OpenMesh read "9" as the keyword,
    // failed on "vertex" and left y and z uninitialised.
    std::string flipped = good;
    ASSERT_EQ(flipped.substr(45, 9), "   vertex");
    flipped[46] = '9';
    expect_error(dir.write("flip46.stl", flipped), "line 4: expected \"vertex x y z\" (corner 1 of 3)");
    // The same through a vertex line that is short, long, or has a number
    // OpenMesh's >> float cannot read whole.
    expect_error(dir.write("short.stl", with(good, "vertex 0 1 0", "vertex 0 1")), "line 5: expected \"vertex x y z\"");
    expect_error(dir.write("long.stl", with(good, "vertex 0 1 0", "vertex 0 1 0 7")), "line 5: expected");
    expect_error(dir.write("dots.stl", with(good, "vertex 0 1 0", "vertex 0 1.5.3 0")),
                 "line 5: \"1.5.3\" is not a finite number");
    expect_error(dir.write("signs.stl", with(good, "vertex 0 1 0", "vertex 0 +-1 0")), "\"+-1\" is not a finite number");
    expect_error(dir.write("hex.stl", with(good, "vertex 0 1 0", "vertex 0 0x1 0")), "\"0x1\" is not a finite number");
    expect_error(dir.write("exp.stl", with(good, "vertex 0 1 0", "vertex 0 1e 0")), "\"1e\" is not a finite number");
    // Finite as a double, but beyond FLT_MAX: OpenMesh stores FLT_MAX and
    // fails the stream, leaving z unread.
    expect_error(dir.write("big.stl", with(good, "vertex 0 1 0", "vertex 0 1e39 0")), "\"1e39\" is not a finite number");
    expect_error(dir.write("inf.stl", with(good, "vertex 0 1 0", "vertex 0 inf 0")), "\"inf\" is not a finite number");
    // A normal is read the same way.
    expect_error(dir.write("normal.stl", with(good, "facet normal 0 0 0", "facet normal 0 nan 0")),
                 "line 2: \"nan\" is not a finite number");
}

TEST(StlAscii, VertexLinesMustFollowOuterLoopDirectly)
{
    TempDir dir;
    // OpenMesh takes the three lines after "outer loop" whatever they are.
    expect_error(dir.write("blank.stl", with(tetra(), "outer loop\n", "outer loop\n\n")),
                 "line 4: expected \"vertex x y z\" (corner 1 of 3) right after \"outer loop\", found a blank line");
    expect_error(dir.write("swapped.stl", with(tetra(), "  outer loop\n   vertex 0 0 0\n", "   vertex 0 0 0\n  outer loop\n")),
                 "line 3: expected \"outer loop\"");
    expect_error(dir.write("two.stl", with(tetra(), "   vertex 1 0 0\n  endloop", "  endloop")),
                 "line 6: expected \"vertex x y z\" (corner 3 of 3)");
    expect_error(dir.write("noend.stl", with(tetra(), "  endloop\n endfacet\n", " endfacet\n")),
                 "line 7: expected \"endloop\"");
    expect_error(dir.write("nofacet.stl", with(tetra(), " endfacet\n", "")), "line 8: expected \"endfacet\"");
    // Blank lines between statements outside a loop are harmless.
    const Mesh m = load_mesh(dir.write("spaced.stl", with(tetra(), " endfacet\n", " endfacet\n\n\t\n")));
    EXPECT_EQ(m.triangle_count(), 4u);
}

TEST(StlAscii, NamesThatStartAFacetInOpenMeshAreRefused)
{
    TempDir dir;
    // "outer" anywhere on a line makes OpenMesh read the next three lines
    // as corners.
    expect_error(dir.write("outer.stl", with(tetra(), "solid tetra", "solid outer space")),
                 "line 1: the solid's name contains \"outer\"");
    expect_error(dir.write("OUTER.stl", with(tetra(), "endsolid tetra", "endsolid OUTER")),
                 "line 30: the solid's name contains \"OUTER\"");
    expect_error(dir.write("normal.stl", with(tetra(), "solid tetra", "solid facet normal 1 2 3")),
                 "contains \"facet normal\"");
    // Other names, including none and non-ASCII ones, are fine.
    EXPECT_EQ(load_mesh(dir.write("plain.stl", with(tetra(), "solid tetra", "solid"))).triangle_count(), 4u);
    EXPECT_EQ(load_mesh(dir.write("utf8.stl", with(tetra(), "solid tetra", "solid T\xc3\xa9traedre Outer"))).triangle_count(),
              4u);
}

TEST(StlAscii, KeywordCase)
{
    TempDir dir;
    // All upper case, as some exporters write, reads correctly.
    std::string upper = tetra();
    for (char& c : upper)
        if (c >= 'a' && c <= 'z')
            c = static_cast<char>(c - 'a' + 'A');
    ASSERT_EQ(upper.find("vertex"), std::string::npos);
    EXPECT_EQ(load_mesh(dir.write("upper.stl", upper)).triangle_count(), 4u);
    // Mixed case: OpenMesh looks for "outer" and "OUTER" only.
    expect_error(dir.write("mixed.stl", with(tetra(), "outer loop", "Outer loop")), "line 3: expected \"outer loop\"");
    expect_error(dir.write("facet.stl", with(tetra(), "facet normal", "Facet normal")),
                 "line 2: expected \"facet normal nx ny nz\" or \"endsolid\"");
}

TEST(StlAscii, LineEnds)
{
    TempDir dir;
    EXPECT_EQ(load_mesh(dir.write("crlf.stl", tetra("facet normal", "", "\r\n"))).triangle_count(), 4u);
    // A lone carriage return hides every line end from OpenMesh's getline.
    expect_error(dir.write("cr.stl", tetra("facet normal", "", "\r")), "line 1: a carriage return not followed by a line feed");
    expect_error(dir.write("ctl.stl", with(tetra(), "vertex 0 1 0", "vertex 0 1\x01 0")), "line 5: holds a control byte (1)");
    // No final line end is fine.
    const std::string t = tetra();
    EXPECT_EQ(load_mesh(dir.write("noeol.stl", t.substr(0, t.size() - 1))).triangle_count(), 4u);
}

TEST(StlAscii, EndsolidAndFacets)
{
    TempDir dir;
    expect_error(dir.write("after.stl", tetra("facet normal", "solid again\n")),
                 "line 31: expected nothing after \"endsolid\", found \"solid again\"");
    EXPECT_EQ(load_mesh(dir.write("blank-after.stl", tetra("facet normal", "\n\n  \n"))).triangle_count(), 4u);
    expect_error(dir.write("none.stl", "solid empty\nendsolid empty\n"), "holds no facets");
    expect_error(dir.write("cut.stl", with(tetra(), "endsolid tetra\n", "")), "truncated: the ASCII STL ends after 4 facets");
    expect_error(dir.write("cutline.stl", tetra().substr(0, 57)), "line 4: truncated inside the line");
    expect_error(dir.write("nosolid.stl", "facet normal 0 0 0\n"), "does not start with \"solid\"");
    // Two corners at one position: OpenMesh drops the triangle.
    expect_error(dir.write("degenerate.stl", with(tetra(), "vertex 0 1 0", "vertex 0 0 0")),
                 "line 5: the facet's corners 1 and 2 are at the same position");
}

TEST(StlAscii, NumbersOpenMeshReadsWhole)
{
    TempDir dir;
    // A sign, a leading point, an exponent, a value too small for a float
    // (read as 0): all read whole by >> float.
    const std::string odd = with(with(with(tetra(), "vertex 0 0 1\n", "vertex +0 .0E0 1.\n"), "vertex 1 0 0\n  endloop\n endfacet\n facet",
                                      "vertex 1e0 -0 0\n  endloop\n endfacet\n facet"),
                                 "facet normal 0 0 0", "facet normal 1e-50 -0.0 +1");
    const Mesh m = load_mesh(dir.write("odd.stl", odd));
    EXPECT_EQ(m.triangle_count(), 4u);
    EXPECT_EQ(m.vertex_count(), 4u);
}

namespace {

// A binary STL of the tetrahedron whose 80-byte header is `header`.
std::string binary_tetra(const std::string& header)
{
    const float tris[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 1, 0, 1, 0},
                              {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    std::string s = header;
    s.resize(80, ' ');
    const std::uint32_t n = 4;
    s.append(reinterpret_cast<const char*>(&n), 4);  // little-endian hosts only, as the test runs
    for (const auto& t : tris) {
        const float normal[3] = {0, 0, 0};
        s.append(reinterpret_cast<const char*>(normal), sizeof normal);
        s.append(reinterpret_cast<const char*>(t), sizeof t);
        s.append(2, '\0');
    }
    return s;
}

// OpenMesh reading the file by name, with its own ASCII-or-binary check.
std::size_t openmesh_faces(const std::string& path)
{
    OpenMesh::PolyMesh_ArrayKernelT<> om;
    OpenMesh::IO::Options opt;
    if (!OpenMesh::IO::read_mesh(om, path, opt))
        return 0;
    return om.n_faces();
}

}  // namespace

TEST(StlAscii, BinaryOrAsciiAsOpenMeshDecides)
{
    TempDir dir;
    std::uint32_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    if (first != 1)
        GTEST_SKIP() << "the binary files here are written in host order";
    // A header starting with "solid" and the size of 4 binary triangles:
    // binary for OpenMesh's check (size only) and for ours.
    for (const std::string& header : {std::string("solid but binary"), std::string("SOLID"), std::string("binary")}) {
        const std::string path = dir.write("b.stl", binary_tetra(header));
        EXPECT_EQ(openmesh_faces(path), 4u) << header;
        EXPECT_EQ(load_mesh(path).triangle_count(), 4u) << header;
    }
    // Text of any other size is ASCII to both.
    const std::string ascii = dir.write("a.stl", tetra());
    EXPECT_EQ(openmesh_faces(ascii), 4u);
    EXPECT_EQ(load_mesh(ascii).triangle_count(), 4u);
    // One byte more than the binary size: OpenMesh takes it for ASCII (and
    // finds no facet), so it is no binary STL here either.
    const std::string longer = dir.write("l.stl", binary_tetra("solid x") + "\n");
    EXPECT_EQ(openmesh_faces(longer), 0u);
    expect_error(longer, "not a binary STL: its header declares 4 triangles, needing 284 bytes, but the file holds 285");
    // The same without "solid": still ASCII to OpenMesh 9 (its check looks
    // at the size only), so no binary STL here.
    const std::string plain = dir.write("p.stl", binary_tetra("binary") + "\n");
    EXPECT_EQ(openmesh_faces(plain), 0u);
    expect_error(plain, "needing 284 bytes, but the file holds 285");
}
