// What the viewer shows, with no widgets and no VTK: a mesh, one keyframe
// track and the interpolation scheme of each view (left to right), plus the
// per-frame work of rotating the mesh through libquat's batch path.
#pragma once

#include "common/keyframes.h"
#include "common/mesh.h"
#include "common/presets.h"

#include <libquat/libquat.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace quatviewer {

// An optional camera, as a scene file stores it (world coordinates).
struct CameraPose {
    bool valid = false;
    std::array<double, 3> position{0, 0, 0};
    std::array<double, 3> focal_point{0, 0, 0};
    std::array<double, 3> view_up{0, 0, 1};
    double view_angle_deg = 30;
};

struct SceneModel {
    // A built-in mesh name ("book") or a file path, as the user gave it.
    std::string mesh_source = "book";
    lqapp::Mesh mesh;
    lqapp::Track track;
    std::vector<lqapp::SchemeSpec> schemes;  // one view each, left to right
    CameraPose camera;

    double start_time() const { return track.start_time(); }
    double end_time() const { return track.end_time(); }
    double duration() const { return end_time() - start_time(); }

    // The orientation of view `view` at time t (clamped to the track), as
    // lqapp::sample gives it. An out-of-range view gives the identity.
    lq_quatd orientation(std::size_t view, double t) const;
};

// The mesh named by `source`: a built-in when lqapp::is_builtin_mesh says
// so, else a file read by lqapp::load_mesh. A file mesh is moved so that
// its bounding-box centre is at the origin, because every rotation is
// about the origin and an off-centre model would swing out of view; the
// built-ins are already modelled about the origin and are left as they are.
// Throws lqapp::MeshError (file problems, naming the file) or
// std::invalid_argument.
lqapp::Mesh load_mesh_source(const std::string& source);

// The scene of a preset: its mesh (built-in), track and schemes.
SceneModel scene_from_preset(const lqapp::Preset& preset);

// "" when the model can be shown (valid mesh, valid track, 1..8 views),
// else a sentence naming the problem.
std::string validate_model(const SceneModel& model);

// Rotates every vertex position and normal of `mesh` by q with
// lq_batchf_rotate, writing packed x,y,z floats to positions_out and
// normals_out (each mesh.vertex_count() * 3 floats; may not overlap the
// mesh's own arrays). q is normalised first (zero quaternion → identity,
// as lq_quatf_normalize). Returns the first non-LQ_OK status of the two
// batch calls (for a valid mesh and these buffers: always LQ_OK).
lq_status rotate_mesh(const lqapp::Mesh& mesh, lq_quatd q, float* positions_out, float* normals_out);

// A vertex whose path makes a readable trail: the one farthest from the
// origin (the first such, for ties). 0 for an empty mesh.
std::size_t default_trail_vertex(const lqapp::Mesh& mesh);

// The positions of vertex `vertex` of `mesh` under view `view` at
// `samples` evenly spaced times from the track start to t (inclusive; one
// sample when t is at or before the start), packed x,y,z. Empty when the
// vertex is out of range or samples == 0.
std::vector<float> trail_points(const SceneModel& model, std::size_t view, std::size_t vertex, double t,
                                std::size_t samples);

}  // namespace quatviewer
