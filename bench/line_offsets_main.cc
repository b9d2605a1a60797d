// colorscan-line-offsets: where whole laser lines of a simulated frame lie off the true surface
// (docs/merging.md, "Line-wise offsets"). Every laser step of one frame is rendered, its line
// extracted and triangulated as the scan does, and each point compared with the exact surface
// along its own camera ray (ray-cast in the simulator's scene, so no mesh fit stands between
// the point and the truth; the object's points only). Per step it prints the mean signed
// distance; the summary splits each row's centre error (in pixels, against where the true plane meets the surface) into
// the detector's part (against the centroid of the noise-free light, hardware/sim/line_truth.h)
// and the light's own part (the centroid against the geometric crossing), and sets the steps'
// offsets beside the albedo gradient across their lines.
// Evaluation only. Usage:
//   colorscan-line-offsets RIG [--seed S] [--frame F] [--uniform-albedo] [--no-albedo-division] [--quiet]
//                          [--rows STEP]   (--rows: every row of that step)
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/camera/camera_model.h"
#include "core/image/bayer.h"
#include "core/laserline/laser_line.h"
#include "core/triangulation/line_triangulator.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/line_truth.h"
#include "hardware/sim/ray_scene.h"
#include "hardware/sim/sim_world.h"

namespace {

using namespace colorscan;

struct Args {
  std::string rig;
  unsigned seed = 1;
  int frame = 0;
  bool uniform_albedo = false, divide_albedo = true, quiet = false;
  int rows_of_step = -1;  // --rows STEP: every row of that step
};

// The exact surface behind a sub-pixel position of the laser picture, in world coordinates.
class SurfaceProbe {
 public:
  SurfaceProbe(const hw::sim::SimWorld& world, int frame) : calibration_(world.true_calibration()) {
    object_ = scene_.AddMesh(world.ObjectInWorld(frame));
    if (world.support()) scene_.AddMesh(world.rig().turntable ? world.SupportInWorld(frame) : *world.support());
    scene_.Commit();
    const Eigen::Isometry3d world_from_camera = calibration_.camera_from_world.inverse();
    rotation_ = world_from_camera.linear();
    center_ = world_from_camera.translation();
  }
  Eigen::Vector3d Ray(double u, double v) const {
    return rotation_ * core::PixelRay(calibration_.camera, Eigen::Vector2d(u, v) - calibration_.filter_shift_px);
  }
  hw::sim::SurfaceHit Hit(double u, double v) const { return scene_.Intersect(center_, Ray(u, v)); }
  int object() const { return object_; }
  const Eigen::Vector3d& center() const { return center_; }

 private:
  const core::Calibration& calibration_;
  hw::sim::RayScene scene_;
  int object_ = -1;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d center_;
};

// One row's figures: the point's signed distance from the surface (mm, + toward the camera),
// the centre's errors in pixels, and the relative red-albedo gradient across the line times the
// line's variance (px): the centroid shift a linear albedo would give a Gaussian profile.
struct RowFigures {
  double distance_mm = 0, error_px = 0, detector_px = NAN, albedo_shift_px = 0;
};

std::optional<RowFigures> MeasureRow(const SurfaceProbe& probe, const Eigen::Vector4d& plane, const core::LineSample& s,
                                     const Eigen::Vector3f& triangulated, double exact_centre) {
  const hw::sim::SurfaceHit hit = probe.Hit(s.u_px, s.row);
  const hw::sim::SurfaceHit left = probe.Hit(s.u_px - 0.5, s.row), right = probe.Hit(s.u_px + 0.5, s.row);
  // The object's points only (the support is a flat grey plinth), away from its edges.
  if (!hit.hit || !left.hit || !right.hit || hit.surface != probe.object() || left.surface != probe.object() ||
      right.surface != probe.object())
    return {};
  const Eigen::Vector3d n = plane.head<3>().normalized();
  const double d = plane[3] / plane.head<3>().norm();
  const double s_here = n.dot(hit.point_mm) + d, ds_du = n.dot(right.point_mm - left.point_mm);
  if (std::abs(ds_du) < 1e-6) return {};
  RowFigures f;
  f.distance_mm = (triangulated.cast<double>() - hit.point_mm).dot(hit.normal);
  f.error_px = s_here / ds_du;  // one Newton step to the crossing of plane and surface
  if (!std::isnan(exact_centre)) f.detector_px = s.u_px - exact_centre;
  const double red = hit.albedo.x(), gradient = right.albedo.x() - left.albedo.x();
  if (red > 1e-3) f.albedo_shift_px = double(s.width_px) * s.width_px * gradient / red;
  return f;
}

struct Sums {
  double n = 0, x = 0, xx = 0;
  void Add(double v) { n += 1, x += v, xx += v * v; }
  double Mean() const { return n ? x / n : 0; }
  double Spread() const { return n > 1 ? std::sqrt(std::max(0.0, xx / n - Mean() * Mean())) : 0; }
};

struct StepFigures {
  int step = 0;
  Sums distance, error, detector, light, albedo;
};

StepFigures MeasureStep(hw::sim::SimWorld& world, const SurfaceProbe& probe, const core::LineTriangulator& triangulator,
                        const core::LaserAlbedo& albedo, int step, int rows_of_step) {
  const hw::sim::SimRigConfig& rig = world.rig();
  world.SetLaserStep(step);
  world.SetLaserOn(true);
  const core::Image8 picture = world.TakePicture(rig.camera.exposure_us);
  world.SetLaserOn(false);
  core::LaserLineOptions options;
  const std::vector<core::LineSample> samples = core::ExtractLaserLine(picture, albedo, world.pixel_format(), options);
  const Eigen::Vector4d plane = *world.true_calibration().laser.PlaneAtStep(step);
  const std::vector<double> exact = hw::sim::ExactLineCentres(world.renderer(), rig, step);
  StepFigures out;
  out.step = step;
  for (const core::TriangulatedSample& p : triangulator.TriangulateOnPlane(plane, samples)) {
    const core::LineSample& s = samples[p.sample_index];
    const std::optional<RowFigures> f = MeasureRow(probe, plane, s, p.x_in_world_mm, exact[s.row]);
    if (!f) continue;
    if (step == rows_of_step)
      std::printf("  row %4d u %8.3f width %.2f px peak %5.1f: %+7.2f um, centre %+.4f px (detector %+.4f), albedo shift %+.4f px\n",
                  s.row, s.u_px, s.width_px, s.peak_dn, 1000 * f->distance_mm, f->error_px, f->detector_px,
                  f->albedo_shift_px);
    out.distance.Add(f->distance_mm);
    out.error.Add(f->error_px);
    out.albedo.Add(f->albedo_shift_px);
    if (!std::isnan(f->detector_px)) out.detector.Add(f->detector_px), out.light.Add(f->error_px - f->detector_px);
  }
  return out;
}

// The spread of the steps' means (steps of at least 20 points), the common offset left out.
double SpreadOfMeans(const std::vector<StepFigures>& steps, Sums StepFigures::*which, double scale) {
  Sums means;
  for (const StepFigures& s : steps)
    if ((s.*which).n >= 20) means.Add((s.*which).Mean() * scale);
  return means.Spread();
}

// How much of the steps' offsets (um) the albedo shift (px) explains: their correlation.
double Correlation(const std::vector<StepFigures>& steps) {
  Sums a, b;
  double ab = 0;
  for (const StepFigures& s : steps)
    if (s.distance.n >= 20) a.Add(s.distance.Mean()), b.Add(s.albedo.Mean()), ab += s.distance.Mean() * s.albedo.Mean();
  if (a.n < 3 || a.Spread() == 0 || b.Spread() == 0) return 0;
  return (ab / a.n - a.Mean() * b.Mean()) / (a.Spread() * b.Spread());
}

std::unique_ptr<hw::sim::SimWorld> MakeWorld(const Args& args) {
  hw::sim::SimRigConfig rig = hw::sim::SimRigByName(args.rig);
  core::TriangleMesh object = hw::sim::MakeBuiltinObject(rig.object);
  if (args.uniform_albedo)
    for (core::Rgb8& c : object.colors) c = {172, 160, 146};  // the pebble's stone everywhere
  const std::string name = rig.object;
  auto world = std::make_unique<hw::sim::SimWorld>(std::move(rig), std::move(object), args.seed);
  world->SetObjectGloss(hw::sim::BuiltinObjectGloss(name, world->object()));
  return world;
}

int Run(const Args& args) {
  const std::unique_ptr<hw::sim::SimWorld> owned = MakeWorld(args);
  hw::sim::SimWorld& world = *owned;
  world.PlaceObjectForFrame(args.frame);
  world.SetLaserOn(false);
  world.SetFilterClosed(false);
  const core::Image8 color = world.TakePicture(world.rig().camera.exposure_us);
  world.SetFilterClosed(true);
  const core::Calibration& truth = world.true_calibration();
  const core::LaserAlbedo albedo =
      args.divide_albedo ? core::LaserAlbedo(core::ToRgb(color, world.pixel_format()), world.pixel_format(), truth.color,
                                             truth.filter_shift_px.x(), truth.filter_shift_px.y())
                         : core::LaserAlbedo();
  const SurfaceProbe probe(world, args.frame);
  const core::LineTriangulator triangulator(world.true_calibration());
  std::vector<StepFigures> steps;
  Sums points;
  const auto& stepper = world.rig().stepper;
  for (int step = stepper.first_step; step < stepper.first_step + stepper.step_count; ++step) {
    steps.push_back(MeasureStep(world, probe, triangulator, albedo, step, args.rows_of_step));
    const StepFigures& s = steps.back();
    if (s.distance.n < 20) continue;
    points.n += s.distance.n, points.x += s.distance.x, points.xx += s.distance.xx;
    if (!args.quiet)
      std::printf("step %3d: %4.0f points, mean %+6.2f um (spread %5.2f), centre %+.4f px (detector %+.4f, light %+.4f), "
                  "albedo shift %+.4f px\n",
                  s.step, s.distance.n, 1000 * s.distance.Mean(), 1000 * s.distance.Spread(), s.error.Mean(),
                  s.detector.Mean(), s.light.Mean(), s.albedo.Mean());
  }
  std::printf("frame %d: %.0f points, mean %+.2f um, points' spread %.2f um; spread of the steps' means %.2f um;\n"
              "  in px: centre %.4f, detector %.4f, light %.4f, albedo shift %.4f; offsets vs albedo shift r = %.2f\n",
              args.frame, points.n, 1000 * points.Mean(), 1000 * points.Spread(),
              SpreadOfMeans(steps, &StepFigures::distance, 1000), SpreadOfMeans(steps, &StepFigures::error, 1),
              SpreadOfMeans(steps, &StepFigures::detector, 1), SpreadOfMeans(steps, &StepFigures::light, 1),
              SpreadOfMeans(steps, &StepFigures::albedo, 1), Correlation(steps));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: colorscan-line-offsets RIG [--seed S] [--frame F] [--uniform-albedo] "
                         "[--no-albedo-division] [--quiet] [--rows STEP]\n");
    return 2;
  }
  try {
    Args args;
    args.rig = argv[1];
    for (int a = 2; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--seed" && a + 1 < argc) args.seed = unsigned(std::stoul(argv[++a]));
      else if (arg == "--frame" && a + 1 < argc) args.frame = std::stoi(argv[++a]);
      else if (arg == "--uniform-albedo") args.uniform_albedo = true;
      else if (arg == "--no-albedo-division") args.divide_albedo = false;
      else if (arg == "--quiet") args.quiet = true;
      else if (arg == "--rows" && a + 1 < argc) args.rows_of_step = std::stoi(argv[++a]);
      else return std::fprintf(stderr, "colorscan-line-offsets: unknown argument '%s'\n", arg.c_str()), 2;
    }
    return Run(args);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-line-offsets: %s\n", ex.what());
    return 1;
  }
}
