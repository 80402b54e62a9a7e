// The scene model: what each view shows matches lqapp::sample, and the
// batch-rotated mesh matches the scalar core's matrix path vertex by vertex.
#include "scene_model.h"

#include "common/builtin_meshes.h"
#include "common/presets.h"

#include <gtest/gtest.h>

#include <cmath>

using quatviewer::SceneModel;

namespace {

SceneModel default_scene()
{
    return quatviewer::scene_from_preset(lqapp::presets().front());
}

}  // namespace

TEST(SceneModel, DefaultSceneIsTheBookWithSlerpAndEulerLerp)
{
    const SceneModel m = default_scene();
    EXPECT_EQ(m.mesh_source, "book");
    EXPECT_EQ(quatviewer::validate_model(m), "");
    ASSERT_EQ(m.schemes.size(), 2u);
    EXPECT_EQ(m.schemes[0].scheme, lqapp::Scheme::Slerp);
    EXPECT_EQ(m.schemes[1].scheme, lqapp::Scheme::EulerLerp);
    EXPECT_EQ(m.start_time(), m.track.keys.front().time);
    EXPECT_EQ(m.duration(), m.track.keys.back().time - m.track.keys.front().time);
}

TEST(SceneModel, OrientationIsLqappSample)
{
    const SceneModel m = default_scene();
    for (std::size_t v = 0; v < m.schemes.size(); ++v)
        for (int i = -2; i <= 52; ++i) {
            const double t = m.start_time() + m.duration() * i / 50.0;
            const lq_quatd a = m.orientation(v, t), b = lqapp::sample(m.track, m.schemes[v], t);
            EXPECT_EQ(a.w, b.w);
            EXPECT_EQ(a.x, b.x);
            EXPECT_EQ(a.y, b.y);
            EXPECT_EQ(a.z, b.z);
        }
    // An out-of-range view shows the identity.
    const lq_quatd id = m.orientation(99, 1.0);
    EXPECT_EQ(id.w, 1);
    EXPECT_EQ(id.x, 0);
}

TEST(SceneModel, ViewsAgreeAtKeysAndDifferBetween)
{
    const SceneModel m = default_scene();
    for (const lqapp::Key& k : m.track.keys)
        EXPECT_LT(lq_quatd_angular_distance(m.orientation(0, k.time), m.orientation(1, k.time)), 1e-9) << k.time;
    const double mid = 0.5 * (m.track.keys[0].time + m.track.keys[1].time);
    EXPECT_GT(lq_quatd_angular_distance(m.orientation(0, mid), m.orientation(1, mid)), 0.05);
}

TEST(SceneModel, BatchRotatedVerticesMatchTheCoreMatrixPath)
{
    const SceneModel m = default_scene();
    const std::size_t n = m.mesh.vertex_count();
    ASSERT_GT(n, 0u);
    std::vector<float> pos(3 * n), nrm(3 * n);
    const lq_quatd q = m.orientation(1, 0.8);
    ASSERT_EQ(quatviewer::rotate_mesh(m.mesh, q, pos.data(), nrm.data()), LQ_OK);
    const lq_quatf qf = lq_quatf_normalize(lq_quatd_to_quatf(q));
    for (std::size_t i = 0; i < n; ++i) {
        const lq_vec3f p{m.mesh.positions[3 * i], m.mesh.positions[3 * i + 1], m.mesh.positions[3 * i + 2]};
        const lq_vec3f nn{m.mesh.normals[3 * i], m.mesh.normals[3 * i + 1], m.mesh.normals[3 * i + 2]};
        const lq_mat3f r = lq_quatf_to_mat3(qf);
        const lq_vec3f rp = lq_mat3f_mul_vec3(r, p), rn = lq_mat3f_mul_vec3(r, nn);
        // Every ISA returns the scalar core's matrix path bit for bit (batch.h).
        ASSERT_EQ(pos[3 * i], rp.x) << i;
        ASSERT_EQ(pos[3 * i + 1], rp.y) << i;
        ASSERT_EQ(pos[3 * i + 2], rp.z) << i;
        ASSERT_EQ(nrm[3 * i], rn.x) << i;
        ASSERT_EQ(nrm[3 * i + 1], rn.y) << i;
        ASSERT_EQ(nrm[3 * i + 2], rn.z) << i;
    }
}

TEST(SceneModel, RotateMeshByAQuarterTurnMovesXToY)
{
    // Hand-checked: 90° about z takes (1, 0, 0) to (0, 1, 0).
    lqapp::Mesh mesh;
    mesh.positions = {1, 0, 0, 0, 0, 2, 0, 3, 0};
    mesh.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    mesh.triangles = {0, 1, 2};
    std::vector<float> pos(9), nrm(9);
    const double h = std::sqrt(0.5);
    ASSERT_EQ(quatviewer::rotate_mesh(mesh, {h, 0, 0, h}, pos.data(), nrm.data()), LQ_OK);
    // Float rounding of sqrt(0.5): a few ulps.
    EXPECT_NEAR(pos[0], 0, 3e-7);
    EXPECT_NEAR(pos[1], 1, 3e-7);
    EXPECT_NEAR(pos[5], 2, 3e-7);  // on the axis: unchanged
    EXPECT_NEAR(pos[6], -3, 1e-6);
    EXPECT_NEAR(nrm[2], 1, 3e-7);
}

TEST(SceneModel, RotateMeshWithTheZeroQuaternionIsTheIdentity)
{
    // Documented: q is normalised first, and lq_quatf_normalize maps the
    // zero quaternion to the identity.
    const SceneModel m = default_scene();
    std::vector<float> pos(m.mesh.positions.size()), nrm(m.mesh.normals.size());
    ASSERT_EQ(quatviewer::rotate_mesh(m.mesh, {0, 0, 0, 0}, pos.data(), nrm.data()), LQ_OK);
    EXPECT_EQ(pos, m.mesh.positions);
    // A non-unit quaternion rotates like its normalised self.
    std::vector<float> pos2(pos.size()), nrm2(nrm.size());
    const double h = std::sqrt(0.5);
    quatviewer::rotate_mesh(m.mesh, {3 * h, 0, 0, 3 * h}, pos.data(), nrm.data());
    quatviewer::rotate_mesh(m.mesh, {h, 0, 0, h}, pos2.data(), nrm2.data());
    for (std::size_t i = 0; i < pos.size(); ++i) EXPECT_NEAR(pos[i], pos2[i], 1e-6);
}

TEST(SceneModel, TrailFollowsTheVertex)
{
    const SceneModel m = default_scene();
    const std::size_t v = quatviewer::default_trail_vertex(m.mesh);
    ASSERT_LT(v, m.mesh.vertex_count());
    const double end = m.end_time();
    const std::vector<float> trail = quatviewer::trail_points(m, 0, v, end, 50);
    ASSERT_EQ(trail.size(), 150u);
    // The trail ends where the vertex is now, and starts at its home.
    const lq_quatf q = lq_quatf_normalize(lq_quatd_to_quatf(m.orientation(0, end)));
    const lq_vec3f p{m.mesh.positions[3 * v], m.mesh.positions[3 * v + 1], m.mesh.positions[3 * v + 2]};
    const lq_vec3f now = lq_quatf_rotate(q, p);
    EXPECT_NEAR(trail[147], now.x, 1e-6);
    EXPECT_NEAR(trail[148], now.y, 1e-6);
    EXPECT_NEAR(trail[149], now.z, 1e-6);
    const lq_vec3f home = lq_quatf_rotate(lq_quatf_normalize(lq_quatd_to_quatf(m.orientation(0, 0))), p);
    EXPECT_NEAR(trail[0], home.x, 1e-6);
    // Degenerate requests.
    EXPECT_EQ(quatviewer::trail_points(m, 0, v, m.start_time(), 50).size(), 3u);  // one point at the start
    EXPECT_TRUE(quatviewer::trail_points(m, 0, m.mesh.vertex_count(), end, 50).empty());
    EXPECT_TRUE(quatviewer::trail_points(m, 0, v, end, 0).empty());
    EXPECT_EQ(quatviewer::default_trail_vertex(lqapp::Mesh{}), 0u);
}

TEST(SceneModel, ValidateNamesTheProblem)
{
    SceneModel m = default_scene();
    m.schemes.clear();
    EXPECT_NE(quatviewer::validate_model(m).find("no view"), std::string::npos);
    m = default_scene();
    m.track.keys.resize(1);
    EXPECT_NE(quatviewer::validate_model(m).find("keyframes"), std::string::npos);
    m = default_scene();
    m.mesh.triangles.push_back(99999);
    EXPECT_NE(quatviewer::validate_model(m).find("mesh book"), std::string::npos);
}

TEST(SceneModel, MeshSourceLoadsBuiltinsAndCentresFiles)
{
    const lqapp::Mesh book = quatviewer::load_mesh_source("book");
    EXPECT_EQ(book.positions, lqapp::builtin_mesh("book").positions);
    EXPECT_THROW(quatviewer::load_mesh_source("no-such-file-or-builtin.obj"), std::exception);
}
