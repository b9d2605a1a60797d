#include "core/calibration/opencv_yaml.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::core {
namespace {

std::string Number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  std::string text = buffer;
  // FileStorage's reals always carry a point or an exponent (a bare 0 would read as an int).
  if (text.find_first_of(".eEn") == std::string::npos) text += ".";
  return text;
}

std::string Matrix(const char* name, int rows, int cols, const std::vector<double>& data) {
  std::ostringstream out;
  out << name << ": !!opencv-matrix\n   rows: " << rows << "\n   cols: " << cols << "\n   dt: d\n   data: [ ";
  for (std::size_t i = 0; i < data.size(); ++i) out << (i ? ", " : "") << Number(data[i]);
  out << " ]\n";
  return out.str();
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

struct YamlMatrix {
  int rows = -1, cols = -1;
  std::vector<double> data;
};

// The top-level scalars and !!opencv-matrix mappings of a FileStorage YAML file.
class FileStorageText {
 public:
  FileStorageText(const std::string& text, std::string source) : source_(std::move(source)) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    if (Trim(line).rfind("%YAML", 0) != 0) Fail("the first line", "%YAML:1.0 (an OpenCV FileStorage YAML file)");
    std::string matrix_key, data_text;
    bool in_data = false;
    while (std::getline(in, line)) {
      if (const auto hash = line.find('#'); hash != std::string::npos && !in_data) line.resize(hash);
      const std::string trimmed = Trim(line);
      if (trimmed.empty() || trimmed == "---") continue;
      if (in_data) {
        data_text += " " + trimmed;
        if (trimmed.find(']') != std::string::npos) EndData(matrix_key, data_text, &in_data);
        continue;
      }
      const auto colon = trimmed.find(':');
      if (colon == std::string::npos) continue;
      const std::string key = trimmed.substr(0, colon), value = Trim(trimmed.substr(colon + 1));
      const bool indented = line.find_first_not_of(' ') > 0;
      if (!indented) {
        matrix_key.clear();
        if (value.rfind("!!opencv-matrix", 0) == 0) matrix_key = key, matrices_[key];
        else scalars_[key] = value;
      } else if (!matrix_key.empty()) {
        YamlMatrix& m = matrices_[matrix_key];
        if (key == "rows") m.rows = std::atoi(value.c_str());
        if (key == "cols") m.cols = std::atoi(value.c_str());
        if (key == "data") {
          data_text = value, in_data = true;
          if (value.find(']') != std::string::npos) EndData(matrix_key, data_text, &in_data);
        }
      }
    }
    if (in_data) Fail(matrix_key + ".data", "a list closed by ]");
  }

  double Scalar(const std::string& key) const {
    const auto it = scalars_.find(key);
    if (it == scalars_.end()) Fail(key, "present");
    char* end = nullptr;
    const double value = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || Trim(end) != "" || !std::isfinite(value)) Fail(key, "a number");
    return value;
  }
  bool Has(const std::string& key) const { return scalars_.count(key) > 0; }

  const YamlMatrix& MatrixOf(const std::string& key) const {
    const auto it = matrices_.find(key);
    if (it == matrices_.end()) Fail(key, "present, an !!opencv-matrix");
    const YamlMatrix& m = it->second;
    if (m.rows < 1 || m.cols < 1 || std::size_t(m.rows) * std::size_t(m.cols) != m.data.size())
      Fail(key, "rows x cols numbers in data");
    return m;
  }

  [[noreturn]] void Fail(const std::string& field, const std::string& expected) const {
    throw InputError(source_ + ": " + field + ": expected " + expected);
  }

 private:
  void EndData(const std::string& key, std::string text, bool* in_data) {
    *in_data = false;
    const auto open = text.find('['), close = text.find(']');
    if (open == std::string::npos || close < open) Fail(key + ".data", "a list [ ... ]");
    std::string list = text.substr(open + 1, close - open - 1);
    for (char& c : list)
      if (c == ',') c = ' ';
    std::istringstream numbers(list);
    std::string token;
    while (numbers >> token) {
      char* end = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(value)) Fail(key + ".data", "numbers (found \"" + token + "\")");
      matrices_[key].data.push_back(value);
    }
  }

  std::string source_;
  std::map<std::string, std::string> scalars_;
  std::map<std::string, YamlMatrix> matrices_;
};

}  // namespace

std::string CameraToOpenCvYaml(const CameraIntrinsics& c, double rms_px) {
  std::ostringstream out;
  out << "%YAML:1.0\n---\n";
  out << "image_width: " << c.width_px << "\nimage_height: " << c.height_px << "\n";
  out << Matrix("camera_matrix", 3, 3, {c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1});
  out << Matrix("distortion_coefficients", 5, 1, {c.distortion.begin(), c.distortion.end()});
  out << "avg_reprojection_error: " << Number(rms_px) << "\n";
  return out.str();
}

void WriteOpenCvYaml(const std::string& path, const CameraIntrinsics& camera, double rms_px) {
  WriteFileAtomically(path, CameraToOpenCvYaml(camera, rms_px));
}

CameraIntrinsics ParseOpenCvYaml(const std::string& text, const std::string& source_name, double* rms_px) {
  const FileStorageText f(text, source_name);
  CameraIntrinsics c;
  const double width = f.Scalar("image_width"), height = f.Scalar("image_height");
  if (width < 1 || height < 1 || width > 100000 || height > 100000 || width != std::floor(width) ||
      height != std::floor(height))
    f.Fail("image_width, image_height", "positive pixel counts");
  c.width_px = int(width), c.height_px = int(height);
  const YamlMatrix& k = f.MatrixOf("camera_matrix");
  if (k.rows != 3 || k.cols != 3) f.Fail("camera_matrix", "a 3 x 3 matrix");
  const auto& m = k.data;
  if (!(m[0] > 0 && m[4] > 0) || m[1] != 0 || m[3] != 0 || m[6] != 0 || m[7] != 0 || m[8] != 1)
    f.Fail("camera_matrix", "[fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0 and no skew");
  c.fx_px = m[0], c.cx_px = m[2], c.fy_px = m[4], c.cy_px = m[5];
  const YamlMatrix& d = f.MatrixOf("distortion_coefficients");
  if (d.rows != 1 && d.cols != 1) f.Fail("distortion_coefficients", "a row or a column of coefficients");
  if (d.data.size() < 4) f.Fail("distortion_coefficients", "at least 4 coefficients (k1 k2 p1 p2 [k3])");
  for (std::size_t i = 5; i < d.data.size(); ++i)
    if (d.data[i] != 0)
      f.Fail("distortion_coefficients", "k1 k2 p1 p2 k3 only (coefficient " + std::to_string(i + 1) +
                                            " is not 0: the rational or thin-prism model is not supported)");
  for (std::size_t i = 0; i < 5 && i < d.data.size(); ++i) c.distortion[i] = d.data[i];
  if (rms_px) *rms_px = f.Has("avg_reprojection_error") ? f.Scalar("avg_reprojection_error") : 0;
  return c;
}

CameraIntrinsics ReadOpenCvYaml(const std::string& path, double* rms_px) {
  return ParseOpenCvYaml(ReadWholeFile(path), path, rms_px);
}

}  // namespace colorscan::core
