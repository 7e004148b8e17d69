#include "bondsim/render/scene_actors.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <charconv>
#include <map>
#include <string>

#include "bondsim/scene/body_mesh.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_instance.h"

namespace bondsim::render {

namespace {

// appends the triangles of `mesh`, moved by `offset`, to points and cells
void appendMesh(const scene::Mesh& mesh, const scene::Transform& offset, vtkPoints* points,
                vtkCellArray* cells) {
  for (const scene::Triangle& t : mesh.triangles) {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const scene::Vec3 p = scene::transformPoint(offset, t.vertices[static_cast<size_t>(k)]);
      ids[k] = points->InsertNextPoint(p.x, p.y, p.z);
    }
    cells->InsertNextCell(3, ids);
  }
}

// the polygon data of one visual: every item's body mesh in frame coordinates
vtkSmartPointer<vtkPolyData> visualGeometry(const scene::SceneInstance& scene,
                                            const scene::VisualNode& visual) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const scene::VisualItem& item : visual.items) {
    const scene::Mesh mesh = scene::bodyMesh(scene.bodies.at(static_cast<size_t>(item.body)));
    appendMesh(mesh, item.offset, points, cells);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(cells);
  return data;
}

// a number exactly, '.' as the decimal point
void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
  out += ' ';
}

// everything visualGeometry() reads for `visual`, as text
std::string geometryKey(const scene::SceneInstance& scene, const scene::VisualNode& visual) {
  std::string key;
  for (const scene::VisualItem& item : visual.items) {
    const scene::BodyNode& b = scene.bodies.at(static_cast<size_t>(item.body));
    key += std::to_string(static_cast<int>(b.kind)) + ' ';
    for (const double v : {b.size.x, b.size.y, b.size.z, b.radius, b.height, b.scale}) {
      appendNumber(key, v);
    }
    key += std::to_string(b.resolution) + ' ';
    for (const auto& rz : b.profile) {
      appendNumber(key, rz[0]);
      appendNumber(key, rz[1]);
    }
    key += b.stlFile.string() + '|';
    for (const double v : item.offset) appendNumber(key, v);
    key += ';';
  }
  return key;
}

// copies a row-major transform into a vtk matrix
void setMatrix(vtkMatrix4x4* m, const scene::Transform& t) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, t[static_cast<size_t>(4 * r + c)]);
  }
}

}  // namespace

SceneActors::SceneActors(const scene::SceneInstance& scene, const scene::Kinematics& kinematics) {
  build(scene, kinematics, nullptr);
}

SceneActors::SceneActors(const scene::SceneInstance& scene, const scene::Kinematics& kinematics,
                         const SceneActors& previous) {
  build(scene, kinematics, &previous);
}

void SceneActors::build(const scene::SceneInstance& scene, const scene::Kinematics& kinematics,
                        const SceneActors* previous) {
  // the previous geometry by key, each taken at most once
  std::multimap<std::string, vtkMapper*> old;
  if (previous != nullptr) {
    for (const SceneActor& a : previous->actors_) old.emplace(a.geometryKey, a.actor->GetMapper());
  }
  actors_.reserve(scene.visuals.size());
  for (const scene::VisualNode& visual : scene.visuals) {
    SceneActor a;
    a.geometryKey = geometryKey(scene, visual);
    a.label = visual.label;
    a.frame = visual.frame;
    a.actor = vtkSmartPointer<vtkActor>::New();
    if (auto same = old.find(a.geometryKey); same != old.end()) {
      a.actor->SetMapper(same->second);
      old.erase(same);
    } else {
      // smooth shading with sharp edges kept (feature angle 30 degrees)
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(visualGeometry(scene, visual));
      normals->SetFeatureAngle(30.0);
      normals->SplittingOn();
      normals->ConsistencyOff();
      normals->AutoOrientNormalsOff();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(normals->GetOutputPort());
      a.actor->SetMapper(mapper);
      ++geometryBuilds_;
    }
    a.actor->GetProperty()->SetColor(visual.colour.r, visual.colour.g, visual.colour.b);
    a.actor->GetProperty()->SetOpacity(visual.opacity);
    a.actor->GetProperty()->SetSpecular(0.2);
    a.actor->GetProperty()->SetSpecularPower(20.0);
    a.placement = vtkSmartPointer<vtkMatrix4x4>::New();
    a.actor->SetUserMatrix(a.placement);
    actors_.push_back(std::move(a));
  }
  updateTransforms(kinematics);
}

SceneActors::~SceneActors() = default;

void SceneActors::addTo(vtkRenderer* renderer) const {
  for (const SceneActor& a : actors_) renderer->AddActor(a.actor);
}

void SceneActors::updateTransforms(const scene::Kinematics& kinematics) {
  for (SceneActor& a : actors_) {
    setMatrix(a.placement, kinematics.frameWorld(static_cast<size_t>(a.frame)));
    a.placement->Modified();
    a.actor->Modified();
  }
}

}  // namespace bondsim::render
