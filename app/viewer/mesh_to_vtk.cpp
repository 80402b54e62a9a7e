#include "mesh_to_vtk.h"

#include "scene_model.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace quatviewer {
namespace {

// Part colours: the book's pages, cover, spine and title block first, so
// the paper's book reads at a glance; then a few distinct hues.
constexpr unsigned char kPalette[][3] = {
    {235, 230, 215}, {40, 90, 170}, {150, 30, 40}, {230, 180, 40},
    {60, 150, 80}, {200, 110, 40}, {120, 80, 160}, {90, 160, 170},
};

// A mesh without parts (most files): one warm colour that reads well under
// the headlight and stands apart from the grey background.
constexpr unsigned char kSinglePart[3] = {215, 165, 110};

vtkFloatArray* float_array(vtkDataArray* a)
{
    return vtkFloatArray::SafeDownCast(a);
}

}  // namespace

vtkSmartPointer<vtkPolyData> make_polydata(const lqapp::Mesh& mesh)
{
    const vtkIdType nv = static_cast<vtkIdType>(mesh.vertex_count());
    const vtkIdType nt = static_cast<vtkIdType>(mesh.triangle_count());

    auto coords = vtkSmartPointer<vtkFloatArray>::New();
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(nv);
    std::copy(mesh.positions.begin(), mesh.positions.end(), coords->GetPointer(0));
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetData(coords);

    auto normals = vtkSmartPointer<vtkFloatArray>::New();
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(nv);
    if (mesh.normals.size() == mesh.positions.size())
        std::copy(mesh.normals.begin(), mesh.normals.end(), normals->GetPointer(0));
    else
        std::fill(normals->GetPointer(0), normals->GetPointer(0) + 3 * nv, 0.0f);

    // Connectivity in VTK 9's offsets + connectivity form: no per-cell count.
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfTuples(nt + 1);
    auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
    conn->SetNumberOfTuples(3 * nt);
    for (vtkIdType t = 0; t <= nt; ++t) offsets->SetValue(t, 3 * t);
    for (vtkIdType i = 0; i < 3 * nt; ++i) conn->SetValue(i, static_cast<vtkIdType>(mesh.triangles[i]));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, conn);

    auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetName("PartColors");
    colors->SetNumberOfComponents(3);
    colors->SetNumberOfTuples(nt);
    const std::size_t palette_size = sizeof kPalette / sizeof kPalette[0];
    for (vtkIdType t = 0; t < nt; ++t) {
        const unsigned char* c =
            mesh.parts.empty() ? kSinglePart : kPalette[mesh.parts[static_cast<std::size_t>(t)] % palette_size];
        colors->SetTypedTuple(t, c);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(cells);
    poly->GetPointData()->SetNormals(normals);
    poly->GetCellData()->SetScalars(colors);
    return poly;
}

lq_status rotate_into(const lqapp::Mesh& mesh, lq_quatd q, vtkPolyData* poly, double* seconds_spent)
{
    vtkFloatArray* pts = poly && poly->GetPoints() ? float_array(poly->GetPoints()->GetData()) : nullptr;
    vtkFloatArray* nrm = poly ? float_array(poly->GetPointData()->GetNormals()) : nullptr;
    if (!pts || !nrm || static_cast<std::size_t>(pts->GetNumberOfTuples()) != mesh.vertex_count() ||
        nrm->GetNumberOfTuples() != pts->GetNumberOfTuples())
        return LQ_ERR_BAD_ARGUMENT;
    const auto start = std::chrono::steady_clock::now();
    const lq_status s = rotate_mesh(mesh, q, pts->GetPointer(0), nrm->GetPointer(0));
    const auto stop = std::chrono::steady_clock::now();
    if (seconds_spent) *seconds_spent = std::chrono::duration<double>(stop - start).count();
    pts->Modified();
    nrm->Modified();
    poly->GetPoints()->Modified();
    poly->Modified();
    return s;
}

}  // namespace quatviewer
