#include "common/mesh_io.h"

#include "common/mesh_prescan.h"
#include "common/mesh_prescan_memory.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

namespace lqapp {

namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

[[noreturn]] void fail(const std::string& path, const std::string& problem)
{
    throw MeshError(path + ": " + problem);
}

std::string str(std::size_t n) { return std::to_string(n); }

const char* extension_of(MeshFormat f)
{
    switch (f) {
    case MeshFormat::Obj: return ".obj";
    case MeshFormat::Off: return ".off";
    case MeshFormat::Ply: return ".ply";
    case MeshFormat::Stl: return ".stl";
    case MeshFormat::Auto: break;
    }
    return "";
}

// OpenMesh reports its trouble on std::cerr through omerr()/omlog()/omout();
// the reason goes into the MeshError instead, so they are muted while it
// works (and restored as they were).
class MuteOpenMesh {
public:
    MuteOpenMesh()
        : err_(::omerr().is_enabled()), log_(::omlog().is_enabled()),
          out_(::omout().is_enabled())
    {
        ::omerr().disable();
        ::omlog().disable();
        ::omout().disable();
    }
    ~MuteOpenMesh()
    {
        if (err_)
            ::omerr().enable();
        if (log_)
            ::omlog().enable();
        if (out_)
            ::omout().enable();
    }
    MuteOpenMesh(const MuteOpenMesh&) = delete;
    MuteOpenMesh& operator=(const MuteOpenMesh&) = delete;

private:
    bool err_, log_, out_;
};

// Below this estimate the memory probe (a handful of /proc and /sys
// reads) costs more than the load itself; a load that small that still
// runs out is caught as a failed allocation.
constexpr std::size_t kProbeThreshold = std::size_t(4) << 20;

std::size_t budget_for(const LoadOptions& options, std::size_t needed)
{
    if (options.memory_budget != 0)
        return options.memory_budget;
    return needed < kProbeThreshold ? SIZE_MAX : prescan::available_memory();
}

std::string read_whole_file(const std::string& path, const LoadOptions& options)
{
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status))
        fail(path, "no such file");
    if (std::filesystem::is_directory(status))
        fail(path, "is a directory, not a mesh file");
    if (!std::filesystem::is_regular_file(status))
        fail(path, "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, "cannot be opened for reading");
    const auto size = std::filesystem::file_size(path, ec);
    const std::size_t expected = ec ? 0 : static_cast<std::size_t>(size);
    // The bytes are held twice at least (here and in OpenMesh's stream).
    const std::size_t twice = expected > SIZE_MAX / 2 ? SIZE_MAX : 2 * expected;
    prescan::check_memory(path, twice, budget_for(options, twice), "reading it");
    // Read in one piece (no doubling growth); a file that grew since it
    // was measured is read to its end.
    std::string bytes(expected, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(expected));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    if (!in.bad() && in.gcount() == static_cast<std::streamsize>(expected))
        bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad())
        fail(path, "could not be read");
    if (bytes.empty())
        fail(path, "the file is empty");
    return bytes;
}

// OpenMesh's OFF reader takes a '#' comment after the header for data; the
// prescan allows them anywhere, so they are blanked out (same offsets).
std::string without_comments(std::string text)
{
    bool in_comment = false;
    for (char& c : text) {
        if (c == '#')
            in_comment = true;
        else if (c == '\n')
            in_comment = false;
        if (in_comment)
            c = ' ';
    }
    return text;
}

// Reads the bytes already checked by the prescan (from memory, so OpenMesh
// sees exactly what was checked, whatever the file's extension).
void read_with_openmesh(const std::string& path, const std::string& bytes, MeshFormat format,
                        const prescan::Declared& declared, PolyMesh& om)
{
    OpenMesh::IO::Options opt;
    if (declared.binary) {
        opt += OpenMesh::IO::Options::Binary;
        if (format == MeshFormat::Stl)
            opt += OpenMesh::IO::Options::LSB;
    }
    std::istringstream stream(format == MeshFormat::Off ? without_comments(bytes) : bytes,
                              std::ios::in | std::ios::binary);
    bool ok = false;
    try {
        MuteOpenMesh mute;
        ok = OpenMesh::IO::read_mesh(om, stream, extension_of(format), opt);
    } catch (const std::bad_alloc&) {
        throw;  // load_mesh reports it
    } catch (const std::length_error&) {
        throw;
    } catch (const std::exception& e) {
        fail(path, std::string("OpenMesh failed: ") + e.what());
    } catch (...) {
        fail(path, "OpenMesh failed with an unknown exception");
    }
    if (!ok)
        fail(path, "OpenMesh could not read it as " + std::string(extension_of(format) + 1) +
                       (declared.binary ? " (binary)" : ""));
}

Mesh to_flat(const std::string& path, const PolyMesh& om, const prescan::Declared& declared,
             MeshFormat format, const LoadOptions& options)
{
    const std::size_t nv = om.n_vertices(), nf = om.n_faces();
    // OpenMesh adds a copy of the vertices of a face it cannot join to the
    // rest (a non-manifold face), so there may be more vertices than
    // declared, never fewer; and every declared face must be there.
    if (format != MeshFormat::Stl && nv < declared.vertices)
        fail(path, "truncated or malformed: " + str(declared.vertices) + " vertices declared, " + str(nv) + " read");
    if (nf != declared.faces)
        fail(path, "truncated or malformed: " + str(declared.faces) + " faces declared, " + str(nf) +
                       " read (missing faces are cut off, degenerate, or refer to missing vertices)");
    if (nf == 0)
        fail(path, "holds no faces");
    if (options.max_vertices != 0 && nv > options.max_vertices)
        fail(path, "holds " + str(nv) + " vertices, more than the limit of " + str(options.max_vertices));

    Mesh mesh;
    mesh.positions.reserve(3 * nv);
    for (const auto vh : om.vertices()) {
        const auto& p = om.point(vh);
        for (int k = 0; k < 3; ++k) {
            if (!std::isfinite(p[k]))
                fail(path, "vertex " + str(static_cast<std::size_t>(vh.idx())) + " has a non-finite coordinate");
            mesh.positions.push_back(p[k]);
        }
    }
    for (const auto fh : om.faces()) {
        std::vector<std::uint32_t> corner;
        for (const auto vh : om.fv_range(fh)) {
            if (!vh.is_valid() || static_cast<std::size_t>(vh.idx()) >= nv)
                fail(path, "face " + str(static_cast<std::size_t>(fh.idx())) + " uses a vertex out of range");
            corner.push_back(static_cast<std::uint32_t>(vh.idx()));
        }
        if (corner.size() < 3)
            fail(path, "face " + str(static_cast<std::size_t>(fh.idx())) + " has fewer than 3 vertices");
        // Fan triangulation keeps the face's winding.
        for (std::size_t i = 1; i + 1 < corner.size(); ++i)
            mesh.triangles.insert(mesh.triangles.end(), {corner[0], corner[i], corner[i + 1]});
        if (options.max_triangles != 0 && mesh.triangle_count() > options.max_triangles)
            fail(path, "holds more than " + str(options.max_triangles) + " triangles, the limit");
    }
    return mesh;
}

}  // namespace

MeshFormat format_from_path(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    if (ext == ".obj")
        return MeshFormat::Obj;
    if (ext == ".off")
        return MeshFormat::Off;
    if (ext == ".ply")
        return MeshFormat::Ply;
    if (ext == ".stl")
        return MeshFormat::Stl;
    return MeshFormat::Auto;
}

Mesh load_mesh(const std::string& path, const LoadOptions& options)
{
    const MeshFormat format = options.format != MeshFormat::Auto ? options.format : format_from_path(path);
    if (format == MeshFormat::Auto) {
        const std::string ext = std::filesystem::path(path).extension().string();
        fail(path, (ext.empty() ? std::string("has no extension") : "unknown extension \"" + ext + "\"") +
                       " (expected .obj, .off, .ply or .stl)");
    }
    try {
        const std::string bytes = read_whole_file(path, options);
        const prescan::Declared declared = prescan::scan(path, bytes, format, options);
        const std::size_t needed = prescan::estimate_load_bytes(declared, format, bytes.size());
        prescan::check_memory(path, needed, budget_for(options, needed), "loading it");
        Mesh mesh;
        {
            PolyMesh om;
            read_with_openmesh(path, bytes, format, declared, om);
            mesh = to_flat(path, om, declared, format, options);
        }
        mesh.name = std::filesystem::path(path).filename().string();
        recompute_normals(mesh);
        const std::string problem = validate(mesh);
        if (!problem.empty())
            fail(path, problem);
        return mesh;
    } catch (const std::bad_alloc&) {
        fail(path, "out of memory while loading (an allocation failed)");
    } catch (const std::length_error&) {
        fail(path, "out of memory while loading (a size beyond what a container can hold)");
    }
}

void save_mesh(const Mesh& mesh, const std::string& path, bool binary)
{
    const MeshFormat format = format_from_path(path);
    if (format == MeshFormat::Auto)
        fail(path, "unknown extension \"" + std::filesystem::path(path).extension().string() +
                       "\" (expected .obj, .off, .ply or .stl)");
    const std::string problem = validate(mesh);
    if (!problem.empty())
        fail(path, "cannot write an invalid mesh: " + problem);
    PolyMesh om;
    std::vector<PolyMesh::VertexHandle> handles;
    handles.reserve(mesh.vertex_count());
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
        handles.push_back(om.add_vertex(
            PolyMesh::Point(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2])));
    std::size_t added = 0;
    try {
        MuteOpenMesh mute;
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            const auto fh = om.add_face(handles[mesh.triangles[3 * t]], handles[mesh.triangles[3 * t + 1]],
                                        handles[mesh.triangles[3 * t + 2]]);
            if (fh.is_valid())
                ++added;
        }
    } catch (const std::exception& e) {
        fail(path, std::string("OpenMesh failed: ") + e.what());
    }
    if (added != mesh.triangle_count())
        fail(path, str(mesh.triangle_count() - added) + " of " + str(mesh.triangle_count()) +
                       " triangles are non-manifold or degenerate and cannot be written through OpenMesh");
    OpenMesh::IO::Options opt;
    if (binary && (format == MeshFormat::Ply || format == MeshFormat::Stl)) {
        opt += OpenMesh::IO::Options::Binary;
        opt += OpenMesh::IO::Options::LSB;
    }
    bool ok = false;
    try {
        MuteOpenMesh mute;
        ok = OpenMesh::IO::write_mesh(om, path, opt, 9);
    } catch (const std::exception& e) {
        fail(path, std::string("OpenMesh failed: ") + e.what());
    }
    if (!ok)
        fail(path, "could not be written");
}

}  // namespace lqapp
