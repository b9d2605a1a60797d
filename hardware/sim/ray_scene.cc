#include "hardware/sim/ray_scene.h"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/calibration/color_chart.h"
#include "core/common/errors.h"

namespace colorscan::hw::sim {
namespace {

struct MeshSurface {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> albedo;  // linear, per vertex
  std::vector<Gloss> gloss;              // per vertex; empty: matt
  std::vector<std::array<std::int32_t, 3>> faces;
};

struct SphereSurface {
  Eigen::Vector3d center;
  double radius;
  Eigen::Vector3d albedo;
  Gloss gloss;
};

Eigen::Vector3d LinearAlbedo(core::Rgb8 c) {
  return {core::SrgbToLinear01(c[0]), core::SrgbToLinear01(c[1]), core::SrgbToLinear01(c[2])};
}

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // One entry per Embree geometry id: a mesh or a sphere.
  std::vector<MeshSurface> meshes;
  std::vector<SphereSurface> spheres;
  std::vector<std::pair<bool, int>> surfaces;  // (is_mesh, index)

  void Attach(RTCGeometry geometry) {
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }

  SurfaceHit RefineMesh(const MeshSurface& mesh, unsigned triangle, const Eigen::Vector3d& o,
                        const Eigen::Vector3d& d) const {
    // Moller-Trumbore in double on the triangle Embree reported.
    const auto& f = mesh.faces[triangle];
    const Eigen::Vector3d& p0 = mesh.vertices[f[0]];
    const Eigen::Vector3d e1 = mesh.vertices[f[1]] - p0, e2 = mesh.vertices[f[2]] - p0;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    SurfaceHit hit;
    if (std::abs(det) < 1e-300) return hit;
    const Eigen::Vector3d s = o - p0;
    const double b1 = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double b2 = d.dot(q) / det;
    hit.t = e2.dot(q) / det;
    hit.hit = true;
    hit.point_mm = o + hit.t * d;
    hit.normal = e1.cross(e2).normalized();
    // Embree may report a hit a hair outside the triangle; keep the colour inside it.
    const double c1 = std::clamp(b1, 0.0, 1.0), c2 = std::clamp(b2, 0.0, 1.0 - c1);
    hit.albedo = (1 - c1 - c2) * mesh.albedo[f[0]] + c1 * mesh.albedo[f[1]] + c2 * mesh.albedo[f[2]];
    if (!mesh.gloss.empty()) {
      const float w0 = float(1 - c1 - c2), w1 = float(c1), w2 = float(c2);
      const Gloss &g0 = mesh.gloss[f[0]], &g1 = mesh.gloss[f[1]], &g2 = mesh.gloss[f[2]];
      hit.gloss.specular = w0 * g0.specular + w1 * g1.specular + w2 * g2.specular;
      hit.gloss.shininess = w0 * g0.shininess + w1 * g1.shininess + w2 * g2.shininess;
    }
    return hit;
  }

  SurfaceHit RefineSphere(const SphereSurface& sphere, const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    SurfaceHit hit;
    const Eigen::Vector3d oc = o - sphere.center;
    const double a = d.squaredNorm(), b = oc.dot(d), c = oc.squaredNorm() - sphere.radius * sphere.radius;
    const double discriminant = b * b - a * c;
    if (discriminant < 0) return hit;
    // The numerically stable form of the nearer root.
    const double root = std::sqrt(discriminant);
    const double t_near = c / (-b + root);
    hit.t = t_near > 0 ? t_near : (-b + root) / a;
    hit.hit = true;
    hit.point_mm = o + hit.t * d;
    hit.normal = (hit.point_mm - sphere.center).normalized();
    hit.albedo = sphere.albedo;
    hit.gloss = sphere.gloss;
    return hit;
  }
};

RayScene::RayScene() : impl_(std::make_unique<Impl>()) {
  // One thread: Embree's scene builds run on the calling thread, so Embree starts no TBB worker
  // pool. Those workers outlive the device and were still running when the process exited, where
  // ThreadSanitizer saw a static destructor free what one had written (docs/reliability.md,
  // "Sanitizers"); the renderer's own parallelism is OpenMP over pixels, which does not use it.
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw core::RuntimeError("simulator: cannot start the Embree ray tracer");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
}

RayScene::~RayScene() {
  rtcReleaseScene(impl_->scene);
  rtcReleaseDevice(impl_->device);
}

int RayScene::AddMesh(const core::TriangleMesh& mesh) {
  MeshSurface surface;
  surface.faces = mesh.faces;
  const std::size_t n = mesh.vertices_mm.size();
  for (std::size_t i = 0; i < n; ++i) {
    surface.vertices.push_back(mesh.vertices_mm[i].cast<double>());
    surface.albedo.push_back(mesh.colors.size() == n ? LinearAlbedo(mesh.colors[i]) : Eigen::Vector3d::Constant(0.5));
  }
  for (const auto& f : mesh.faces)
    for (int index : f)
      if (index < 0 || static_cast<std::size_t>(index) >= n)
        throw core::InputError("simulator: a mesh face names vertex " + std::to_string(index) + " of " + std::to_string(n));

  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), n));
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) vertices[3 * i + a] = mesh.vertices_mm[i][a];
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.faces.size()));
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
    for (int a = 0; a < 3; ++a) indices[3 * i + a] = static_cast<unsigned>(mesh.faces[i][a]);
  impl_->Attach(geometry);
  impl_->meshes.push_back(std::move(surface));
  impl_->surfaces.emplace_back(true, static_cast<int>(impl_->meshes.size()) - 1);
  return static_cast<int>(impl_->surfaces.size()) - 1;
}

int RayScene::AddSphere(const Eigen::Vector3d& center, double radius, core::Rgb8 color) {
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                        4 * sizeof(float), 1));
  v[0] = float(center.x());
  v[1] = float(center.y());
  v[2] = float(center.z());
  v[3] = float(radius);
  impl_->Attach(geometry);
  impl_->spheres.push_back({center, radius, LinearAlbedo(color)});
  impl_->surfaces.emplace_back(false, static_cast<int>(impl_->spheres.size()) - 1);
  return static_cast<int>(impl_->surfaces.size()) - 1;
}

void RayScene::SetUniformGloss(int surface, const Gloss& gloss) {
  const auto [is_mesh, index] = impl_->surfaces.at(surface);
  if (!is_mesh) {
    impl_->spheres[index].gloss = gloss;
    return;
  }
  MeshSurface& mesh = impl_->meshes[index];
  mesh.gloss.assign(mesh.vertices.size(), gloss);
}

void RayScene::SetVertexGloss(int surface, const std::vector<Gloss>& per_vertex) {
  const auto [is_mesh, index] = impl_->surfaces.at(surface);
  if (!is_mesh) throw core::InputError("simulator: per-vertex gloss given for a sphere");
  MeshSurface& mesh = impl_->meshes[index];
  if (per_vertex.size() != mesh.vertices.size())
    throw core::InputError("simulator: " + std::to_string(per_vertex.size()) + " gloss values for a mesh of " +
                           std::to_string(mesh.vertices.size()) + " vertices");
  mesh.gloss = per_vertex;
}

void RayScene::Commit() { rtcCommitScene(impl_->scene); }

SurfaceHit RayScene::Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray{};
  ray.ray.org_x = float(o.x());
  ray.ray.org_y = float(o.y());
  ray.ray.org_z = float(o.z());
  ray.ray.dir_x = float(d.x());
  ray.ray.dir_y = float(d.y());
  ray.ray.dir_z = float(d.z());
  ray.ray.tnear = 0.f;
  ray.ray.tfar = std::numeric_limits<float>::infinity();
  ray.ray.mask = 0xFFFFFFFFu;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &ray);
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  const auto [is_mesh, index] = impl_->surfaces[ray.hit.geomID];
  SurfaceHit hit = is_mesh ? impl_->RefineMesh(impl_->meshes[index], ray.hit.primID, o, d)
                           : impl_->RefineSphere(impl_->spheres[index], o, d);
  if (!hit.hit) return {};
  hit.surface = static_cast<int>(ray.hit.geomID);
  if (hit.normal.dot(d) > 0) hit.normal = -hit.normal;
  return hit;
}

bool RayScene::Occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const Eigen::Vector3d d = to - from;
  RTCRay ray{};
  ray.org_x = float(from.x());
  ray.org_y = float(from.y());
  ray.org_z = float(from.z());
  ray.dir_x = float(d.x());
  ray.dir_y = float(d.y());
  ray.dir_z = float(d.z());
  // Skip 2 um at the start (the surface the ray leaves) and stop just short of the end.
  const double length = d.norm();
  ray.tnear = float(2e-3 / length);
  ray.tfar = float(1.0 - 2e-3 / length);
  ray.mask = 0xFFFFFFFFu;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace colorscan::hw::sim
