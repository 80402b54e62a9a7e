// The per-format pre-scans behind prescan::scan (internal to
// lqapp_common); each file's top comment gives the grammar it accepts.
#pragma once

#include "common/mesh_prescan.h"

namespace lqapp::prescan {

Declared scan_obj(const std::string& path, const std::string& bytes, const LoadOptions& limits);
Declared scan_off(const std::string& path, const std::string& bytes, const LoadOptions& limits);
Declared scan_ply(const std::string& path, const std::string& bytes, const LoadOptions& limits);
Declared scan_stl(const std::string& path, const std::string& bytes, const LoadOptions& limits);

}  // namespace lqapp::prescan
