#include "common/mesh_prescan.h"

#include "common/mesh_prescan_formats.h"
#include "common/mesh_prescan_text.h"

namespace lqapp::prescan {

Declared scan(const std::string& path, const std::string& bytes, MeshFormat format, const LoadOptions& limits)
{
    switch (format) {
    case MeshFormat::Off: return scan_off(path, bytes, limits);
    case MeshFormat::Ply: return scan_ply(path, bytes, limits);
    case MeshFormat::Stl: return scan_stl(path, bytes, limits);
    case MeshFormat::Obj: return scan_obj(path, bytes, limits);
    case MeshFormat::Auto: break;
    }
    fail(path, "unknown mesh format");
}

}  // namespace lqapp::prescan
