// lqapp::Mesh → vtkPolyData, and the per-frame update that writes
// libquat's rotated vertices straight into the polydata's buffers.
#pragma once

#include "common/mesh.h"

#include <libquat/libquat.h>

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace quatviewer {

// Float points and point normals (copies of the mesh's, unrotated),
// triangles, and per-cell RGB colours from mesh.parts (a fixed palette; a
// mesh with no parts is one colour).
vtkSmartPointer<vtkPolyData> make_polydata(const lqapp::Mesh& mesh);

// Rotates the mesh's vertices and normals by q (rotate_mesh, i.e.
// lq_batchf_rotate) directly into `poly`'s point and normal arrays, then
// marks them Modified(). `poly` must come from make_polydata(mesh).
// Returns the batch status; seconds_spent (if not null) receives the
// wall-clock time of the libquat calls alone.
lq_status rotate_into(const lqapp::Mesh& mesh, lq_quatd q, vtkPolyData* poly, double* seconds_spent);

}  // namespace quatviewer
