#include "core/render/point_render.h"

#include <limits>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {

void RenderPointsToPng(const PointCloud& cloud, const std::string& png_path, const PointRenderOptions& o) {
  cv::Mat image(o.height_px, o.width_px, CV_8UC3, cv::Scalar(o.background[2], o.background[1], o.background[0]));
  if (!cloud.empty()) {
    Eigen::Vector3f low = cloud.positions_mm.front(), high = low;
    for (const auto& p : cloud.positions_mm) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    const Eigen::Vector3f center = 0.5f * (low + high);
    const float radius = std::max(0.5f * (high - low).norm(), 1e-3f);
    // An orthographic view: z up in the picture, the viewer at (azimuth, elevation).
    const double az = o.azimuth_deg * M_PI / 180, el = o.elevation_deg * M_PI / 180;
    const Eigen::Vector3f toward_viewer(float(std::cos(az) * std::cos(el)), float(std::sin(az) * std::cos(el)),
                                        float(std::sin(el)));
    const Eigen::Vector3f right = Eigen::Vector3f::UnitZ().cross(toward_viewer).normalized();
    const Eigen::Vector3f up = toward_viewer.cross(right);
    const float scale = 0.95f * std::min(o.width_px, o.height_px) / (2 * radius);
    std::vector<float> depth(std::size_t(o.width_px) * o.height_px, -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f d = cloud.positions_mm[i] - center;
      const int x = int(o.width_px / 2 + scale * d.dot(right));
      const int y = int(o.height_px / 2 - scale * d.dot(up));
      const float z = d.dot(toward_viewer);
      float shade = 1.f;
      if (cloud.has_normals()) shade = 0.35f + 0.65f * std::abs(cloud.normals[i].dot(toward_viewer));
      const Rgb8 c = cloud.has_colors() ? cloud.colors[i] : Rgb8{220, 220, 220};
      const cv::Vec3b bgr(cv::saturate_cast<uchar>(c[2] * shade), cv::saturate_cast<uchar>(c[1] * shade),
                          cv::saturate_cast<uchar>(c[0] * shade));
      for (int dy = 0; dy < o.splat_px; ++dy)
        for (int dx = 0; dx < o.splat_px; ++dx) {
          const int px = x + dx, py = y + dy;
          if (px < 0 || py < 0 || px >= o.width_px || py >= o.height_px) continue;
          float& zbuf = depth[std::size_t(py) * o.width_px + px];
          if (z <= zbuf) continue;
          zbuf = z;
          image.at<cv::Vec3b>(py, px) = bgr;
        }
    }
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) throw RuntimeError("cannot encode " + png_path + " as PNG");
  WriteFileAtomically(png_path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace colorscan::core
