#include "core/calibration/calibration_file.h"

#include <Eigen/SVD>

#include "core/calibration/color_correction.h"
#include "core/common/errors.h"
#include "core/io/json_fields.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {
namespace {

using Fields = JsonFields;

// [R | t] from M = K [R | t] (up to scale), with R made exactly orthonormal.
Eigen::Isometry3d PoseFromProjection(const Eigen::Matrix<double, 3, 4>& m, const Eigen::Matrix3d& k) {
  Eigen::Matrix<double, 3, 4> rt = k.inverse() * m;
  double scale = rt.block<1, 3>(2, 0).norm();
  if (Eigen::Matrix3d(rt.leftCols<3>()).determinant() < 0) scale = -scale;
  rt /= scale;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(rt.leftCols<3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  pose.translation() = rt.col(3);
  return pose;
}

CameraIntrinsics ParseCamera(const Fields& f, const Json& camera) {
  CameraIntrinsics c;
  const auto size = f.Numbers(f.Get(camera, "image_size", "camera"), "camera.image_size", 2);
  if (size[0] < 1 || size[1] < 1 || size[0] > 100000 || size[1] > 100000)
    f.Fail("camera.image_size", "two positive pixel counts");
  c.width_px = static_cast<int>(size[0]);
  c.height_px = static_cast<int>(size[1]);
  const Eigen::Matrix3d k = f.Matrix<3, 3>(f.Get(camera, "K", "camera"), "camera.K");
  if (k(0, 0) <= 0 || k(1, 1) <= 0 || k(2, 2) != 1 || k(1, 0) != 0 || k(2, 0) != 0 || k(2, 1) != 0)
    f.Fail("camera.K", "[[fx,0,cx],[0,fy,cy],[0,0,1]] with fx, fy > 0");
  c.fx_px = k(0, 0);
  c.fy_px = k(1, 1);
  c.cx_px = k(0, 2);
  c.cy_px = k(1, 2);
  const auto d = f.Numbers(f.Get(camera, "distortion", "camera"), "camera.distortion", 5);
  std::copy(d.begin(), d.end(), c.distortion.begin());
  return c;
}

Eigen::Vector4d ParsePlane(const Fields& f, const Json& value, const std::string& path) {
  const auto p = f.Numbers(value, path, 4);
  Eigen::Vector4d plane(p[0], p[1], p[2], p[3]);
  const double norm = plane.head<3>().norm();
  if (std::abs(norm - 1.0) > 1e-6) f.Fail(path, "a plane [a, b, c, d] with a unit normal (a, b, c)");
  return plane;
}

// Version 2: laser.rotating.microstep_correction, filter_shift_px and color.ccm (all optional).
void ParseMicrostepCorrection(const Fields& f, const Json& c, RotatingPlaneModel* m) {
  const std::string path = "laser.rotating.microstep_correction";
  m->microsteps_per_full_step = f.Integer(f.Get(c, "microsteps_per_full_step", path), path + ".microsteps_per_full_step", 2, 256);
  const auto terms = f.Numbers(f.Get(c, "terms_deg", path), path + ".terms_deg", 8);
  for (std::size_t i = 0; i < 8; ++i) {
    // A microstep error is a few percent of a full step; a degree would be a broken fit.
    if (std::abs(terms[i]) > 1.0) f.Fail(path + ".terms_deg[" + std::to_string(i) + "]", "from -1 to 1 (degrees)");
    m->microstep_terms_deg[i] = terms[i];
  }
}

Eigen::Vector2d ParseFilterShift(const Fields& f, const Json& value) {
  const auto shift = f.Numbers(value, "filter_shift_px", 2);
  for (int i = 0; i < 2; ++i)
    if (std::abs(shift[i]) > 50)
      f.Fail("filter_shift_px[" + std::to_string(i) + "]", "from -50 to 50 (pixels; a filter glass shifts the image by a few)");
  return {shift[0], shift[1]};
}

LaserCalibration ParseLaser(const Fields& f, const Json& laser) {
  LaserCalibration l;
  const Json& model = f.Get(laser, "model", "laser");
  if (!model.is_string() || (model != "per-step" && model != "rotating"))
    f.Fail("laser.model", "\"per-step\" or \"rotating\"");
  const Json& planes = f.Get(laser, "planes", "laser");
  if (!planes.is_array()) f.Fail("laser.planes", "an array of planes");
  for (std::size_t i = 0; i < planes.size(); ++i)
    l.planes.push_back(ParsePlane(f, planes[i], "laser.planes[" + std::to_string(i) + "]"));
  l.rms_mm = f.Number(f.Get(laser, "rms_mm", "laser"), "laser.rms_mm");
  if (laser.contains("first_step")) l.first_step = static_cast<int>(f.Number(laser["first_step"], "laser.first_step"));
  if (laser.contains("rotating")) {
    const Json& r = laser["rotating"];
    RotatingPlaneModel m;
    const auto p = f.Numbers(f.Get(r, "axis_point_mm", "laser.rotating"), "laser.rotating.axis_point_mm", 3);
    const auto a = f.Numbers(f.Get(r, "axis_dir", "laser.rotating"), "laser.rotating.axis_dir", 3);
    m.axis_point_mm = {p[0], p[1], p[2]};
    m.axis_dir = {a[0], a[1], a[2]};
    if (m.axis_dir.norm() < 1e-9) f.Fail("laser.rotating.axis_dir", "a non-zero direction");
    m.axis_dir.normalize();
    m.plane_at_zero = ParsePlane(f, f.Get(r, "plane_at_zero", "laser.rotating"), "laser.rotating.plane_at_zero");
    m.step_deg = f.Number(f.Get(r, "step_deg", "laser.rotating"), "laser.rotating.step_deg");
    m.first_step = static_cast<int>(f.Number(f.Get(r, "first_step", "laser.rotating"), "laser.rotating.first_step"));
    if (r.contains("microstep_correction")) ParseMicrostepCorrection(f, r["microstep_correction"], &m);
    l.rotating = m;
  }
  if (model == "rotating" && !l.rotating) f.Fail("laser.rotating", "present when laser.model is \"rotating\"");
  if (l.planes.empty() && !l.rotating) f.Fail("laser.planes", "a non-empty array of planes");
  return l;
}

// Version 3: the optional `turntable` block (calibrate turntable, docs/calibration.md).
TurntableAxis ParseTurntable(const Fields& f, const Json& t) {
  TurntableAxis a;
  const auto p = f.Numbers(f.Get(t, "axis_point_mm", "turntable"), "turntable.axis_point_mm", 3);
  const auto d = f.Numbers(f.Get(t, "axis_dir", "turntable"), "turntable.axis_dir", 3);
  a.axis_point_mm = {p[0], p[1], p[2]};
  a.axis_dir = {d[0], d[1], d[2]};
  if (std::abs(a.axis_dir.norm() - 1.0) > 1e-6) f.Fail("turntable.axis_dir", "a unit direction [x, y, z]");
  a.deg_per_step = f.Number(f.Get(t, "deg_per_step", "turntable"), "turntable.deg_per_step");
  if (!(std::abs(a.deg_per_step) > 1e-7 && std::abs(a.deg_per_step) < 90))
    f.Fail("turntable.deg_per_step", "a non-zero angle per motor step below 90 (degrees)");
  a.rms_mm = f.NumberIn(f.Get(t, "rms_mm", "turntable"), "turntable.rms_mm", 0, 1e3);
  if (t.contains("axis_dir_sd_deg")) a.axis_dir_sd_deg = f.NumberIn(t["axis_dir_sd_deg"], "turntable.axis_dir_sd_deg", 0, 180);
  if (t.contains("axis_point_sd_mm")) a.axis_point_sd_mm = f.NumberIn(t["axis_point_sd_mm"], "turntable.axis_point_sd_mm", 0, 1e4);
  if (t.contains("deg_per_step_sd")) a.deg_per_step_sd = f.NumberIn(t["deg_per_step_sd"], "turntable.deg_per_step_sd", 0, 90);
  if (t.contains("views")) a.views = f.Integer(t["views"], "turntable.views", 0, 100000);
  return a;
}

Json TurntableJson(const TurntableAxis& a) {
  return {{"axis_point_mm", {a.axis_point_mm.x(), a.axis_point_mm.y(), a.axis_point_mm.z()}},
          {"axis_dir", {a.axis_dir.x(), a.axis_dir.y(), a.axis_dir.z()}},
          {"deg_per_step", a.deg_per_step}, {"rms_mm", a.rms_mm}, {"axis_dir_sd_deg", a.axis_dir_sd_deg},
          {"axis_point_sd_mm", a.axis_point_sd_mm}, {"deg_per_step_sd", a.deg_per_step_sd}, {"views", a.views}};
}

Json PlaneJson(const Eigen::Vector4d& v) { return Json::array({v[0], v[1], v[2], v[3]}); }
Json VectorJson(const Eigen::Vector3d& v) { return Json::array({v[0], v[1], v[2]}); }

}  // namespace

Calibration ParseCalibration(const std::string& json_text, const std::string& source_name) {
  const Fields f(source_name);
  const Json root = f.Parse(json_text);
  const Json& format = f.Get(root, "format", "");
  if (format != "colorscan-calibration") f.Fail("format", "\"colorscan-calibration\"");
  const double version = f.Number(f.Get(root, "version", ""), "version");
  if (version > 3)
    f.Fail("version", "1 to 3 (the file is version " + Json(version).dump() + ", written by a newer colorscan; this one reads versions 1 to 3)");
  if (version != 1 && version != 2 && version != 3) f.Fail("version", "1, 2 or 3 (this colorscan reads calibration versions 1 to 3)");

  Calibration cal;
  const Json& camera = f.Get(root, "camera", "");
  cal.camera = ParseCamera(f, camera);
  const Eigen::Matrix<double, 3, 4> m = f.Matrix<3, 4>(f.Get(camera, "M", "camera"), "camera.M");
  cal.camera_from_world = PoseFromProjection(m, cal.camera.K());
  cal.camera_rms_px = f.Number(f.Get(camera, "rms_px", "camera"), "camera.rms_px");
  // A camera-only calibration (before `calibrate laser`) has no laser section.
  if (root.contains("laser")) cal.laser = ParseLaser(f, root["laser"]);
  if (root.contains("filter_shift_px")) cal.filter_shift_px = ParseFilterShift(f, root["filter_shift_px"]);
  if (root.contains("turntable") && version < 3) f.Fail("version", "3 for a file with turntable");
  if (root.contains("turntable")) cal.turntable = ParseTurntable(f, root["turntable"]);
  if (version < 2 && (root.contains("filter_shift_px") || (cal.laser.rotating && cal.laser.rotating->microsteps_per_full_step)))
    f.Fail("version", "2 for a file with filter_shift_px or laser.rotating.microstep_correction");
  if (root.contains("color")) {
    const Json& color = root["color"];
    cal.color.black_dn = f.Number(f.Get(color, "black_dn", "color"), "color.black_dn");
    const auto w = f.Numbers(f.Get(color, "white_dn", "color"), "color.white_dn", 3);
    cal.color.white_dn = {w[0], w[1], w[2]};
    if ((cal.color.white_dn.array() <= cal.color.black_dn).any())
      f.Fail("color.white_dn", "three values above color.black_dn");
    // Optional (files from before the color chart have none: the identity).
    if (color.contains("ccm")) {
      if (version < 2) f.Fail("version", "2 for a file with color.ccm");
      cal.color.ccm = f.Matrix<3, 3>(color["ccm"], "color.ccm");
      if (const std::string problem = ValidateColorMatrix(cal.color.ccm); !problem.empty())
        f.Fail("color.ccm", problem);
    }
  }
  return cal;
}

Calibration ReadCalibration(const std::string& path) { return ParseCalibration(ReadWholeFile(path), path); }

std::string CalibrationToJson(const Calibration& cal) {
  Json camera = {
      {"image_size", {cal.camera.width_px, cal.camera.height_px}},
      {"K", ToJson(Eigen::MatrixXd(cal.camera.K()))},
      {"distortion", cal.camera.distortion},
      {"M", ToJson(Eigen::MatrixXd(cal.ProjectionMatrix()))},
      {"rms_px", cal.camera_rms_px},
  };
  Json planes = Json::array();
  for (const auto& p : cal.laser.planes) planes.push_back(PlaneJson(p));
  Json laser = {{"model", cal.laser.rotating && cal.laser.planes.empty() ? "rotating" : "per-step"},
                {"planes", planes},
                {"first_step", cal.laser.first_step},
                {"rms_mm", cal.laser.rms_mm}};
  if (cal.laser.rotating) {
    const auto& r = *cal.laser.rotating;
    laser["rotating"] = {{"axis_point_mm", VectorJson(r.axis_point_mm)}, {"axis_dir", VectorJson(r.axis_dir)},
                         {"plane_at_zero", PlaneJson(r.plane_at_zero)}, {"step_deg", r.step_deg},
                         {"first_step", r.first_step}};
    if (r.microsteps_per_full_step > 0)
      laser["rotating"]["microstep_correction"] = {{"microsteps_per_full_step", r.microsteps_per_full_step},
                                                   {"terms_deg", r.microstep_terms_deg}};
  }
  Json color = {{"black_dn", cal.color.black_dn}, {"white_dn", VectorJson(cal.color.white_dn)}};
  if (!cal.color.ccm.isIdentity(0)) color["ccm"] = ToJson(Eigen::MatrixXd(cal.color.ccm));
  Json root = {{"format", "colorscan-calibration"}, {"version", 1},
               {"camera", camera}, {"laser", laser}, {"color", color}};
  if (cal.laser.planes.empty() && !cal.laser.rotating) root.erase("laser");  // camera-only
  // Version 2 only when a field of it is there, so that older colorscans still read the rest
  // (a version-1 reader would silently ignore the shift, the correction or the colour matrix: it
  // must refuse).
  const bool corrected = cal.laser.rotating && cal.laser.rotating->microsteps_per_full_step > 0;
  if (!cal.filter_shift_px.isZero() || corrected || !cal.color.ccm.isIdentity(0)) root["version"] = 2;
  if (!cal.filter_shift_px.isZero()) root["filter_shift_px"] = {cal.filter_shift_px.x(), cal.filter_shift_px.y()};
  // Version 3 only with a turntable block (a version-2 reader would drop it unseen).
  if (cal.turntable) {
    root["version"] = 3;
    root["turntable"] = TurntableJson(*cal.turntable);
  }
  return root.dump(2) + "\n";
}

void WriteCalibration(const std::string& path, const Calibration& calibration) {
  WriteFileAtomically(path, CalibrationToJson(calibration));
}

}  // namespace colorscan::core
