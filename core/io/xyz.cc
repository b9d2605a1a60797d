#include "core/io/xyz.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/errors.h"
#include "core/io/atomic_writer.h"
#include "core/io/mapped_file.h"

namespace colorscan::core {
namespace {

enum class Column { kSkip, kX, kY, kZ, kRed, kGreen, kBlue, kNx, kNy, kNz };

bool IsSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; }

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSeparator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsSeparator(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

Column ColumnNamed(std::string_view name) {
  std::string n(name);
  for (char& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (n.size() > 3 && n.compare(n.size() - 3, 3, "_mm") == 0) n.resize(n.size() - 3);
  if (n == "x" || n == "//x") return Column::kX;
  if (n == "y") return Column::kY;
  if (n == "z") return Column::kZ;
  if (n == "red" || n == "r") return Column::kRed;
  if (n == "green" || n == "g") return Column::kGreen;
  if (n == "blue" || n == "b") return Column::kBlue;
  if (n == "nx") return Column::kNx;
  if (n == "ny") return Column::kNy;
  if (n == "nz") return Column::kNz;
  return Column::kSkip;
}

std::vector<Column> PositionalColumns(std::size_t count) {
  std::vector<Column> columns = {Column::kX, Column::kY, Column::kZ};
  if (count >= 6) columns.insert(columns.end(), {Column::kRed, Column::kGreen, Column::kBlue});
  if (count >= 9) columns.insert(columns.end(), {Column::kNx, Column::kNy, Column::kNz});
  columns.resize(count, Column::kSkip);
  return columns;
}

bool ParseNumber(std::string_view text, double* value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::uint8_t ToColor(double v) { return std::isfinite(v) ? std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))) : 0; }

class Parser {
 public:
  Parser(const std::string& path) : path_(path) {}

  void Line(std::string_view line, std::size_t number) {
    if (line.empty() || line[0] == '#' || line.substr(0, 2) == "//") return;
    const auto fields = SplitFields(line);
    if (fields.empty()) return;
    double value = 0;
    if (!have_columns_ && !ParseNumber(fields[0], &value)) {  // a header line
      for (auto f : fields) columns_.push_back(ColumnNamed(f));
      have_columns_ = true;
      Allocate();
      return;
    }
    if (!have_columns_) {
      columns_ = PositionalColumns(fields.size());
      have_columns_ = true;
      Allocate();
    }
    if (fields.size() < min_fields_)
      throw InputError(path_ + ": line " + std::to_string(number) + " has " + std::to_string(fields.size()) +
                       " values, expected at least " + std::to_string(min_fields_));
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
    Rgb8 c{0, 0, 0};
    for (std::size_t k = 0; k < fields.size() && k < columns_.size(); ++k) {
      if (columns_[k] == Column::kSkip) continue;
      if (!ParseNumber(fields[k], &value))
        throw InputError(path_ + ": line " + std::to_string(number) + ": '" + std::string(fields[k].substr(0, 16)) +
                         "' is not a number");
      switch (columns_[k]) {
        case Column::kX: p.x() = float(value); break;
        case Column::kY: p.y() = float(value); break;
        case Column::kZ: p.z() = float(value); break;
        case Column::kRed: c[0] = ToColor(value); break;
        case Column::kGreen: c[1] = ToColor(value); break;
        case Column::kBlue: c[2] = ToColor(value); break;
        case Column::kNx: n.x() = float(value); break;
        case Column::kNy: n.y() = float(value); break;
        case Column::kNz: n.z() = float(value); break;
        case Column::kSkip: break;
      }
    }
    cloud_.positions_mm.push_back(p);
    if (colors_) cloud_.colors.push_back(c);
    if (normals_) cloud_.normals.push_back(n);
  }

  PointCloud Finish() {
    if (cloud_.empty()) throw InputError(path_ + ": no points (expected lines of x y z [r g b])");
    return std::move(cloud_);
  }

 private:
  bool Has(Column c) const { return std::find(columns_.begin(), columns_.end(), c) != columns_.end(); }
  void Allocate() {
    if (!Has(Column::kX) || !Has(Column::kY) || !Has(Column::kZ))
      throw InputError(path_ + ": the header names no x, y, z columns");
    colors_ = Has(Column::kRed) && Has(Column::kGreen) && Has(Column::kBlue);
    normals_ = Has(Column::kNx) && Has(Column::kNy) && Has(Column::kNz);
    for (std::size_t k = 0; k < columns_.size(); ++k)
      if (columns_[k] != Column::kSkip) min_fields_ = k + 1;
  }

  const std::string& path_;
  std::vector<Column> columns_;
  bool have_columns_ = false, colors_ = false, normals_ = false;
  std::size_t min_fields_ = 3;
  PointCloud cloud_;
};

}  // namespace

PointCloud ReadXyzBytes(std::string_view bytes, const std::string& path) {
  Parser parser(path);
  std::size_t start = 0, number = 1;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    parser.Line(bytes.substr(start, end - start), number++);
    start = end + 1;
  }
  return parser.Finish();
}

PointCloud ReadXyz(const std::string& path) {
  const MappedFile file(path);
  return ReadXyzBytes(file.bytes(), path);
}

void WriteXyz(const std::string& path, const PointCloud& cloud, XyzStyle style) {
  if ((cloud.has_colors() && cloud.colors.size() != cloud.size()) || (cloud.has_normals() && cloud.normals.size() != cloud.size()))
    throw RuntimeError("cannot write " + path + ": colors or normals do not match the points");
  const bool csv = style == XyzStyle::kCsv;
  const char sep = csv ? ',' : ' ';
  AtomicFileWriter file(path);
  std::string out;
  if (csv) {
    out = "x_mm,y_mm,z_mm";
    if (cloud.has_colors()) out += ",red,green,blue";
    if (cloud.has_normals()) out += ",nx,ny,nz";
    out += '\n';
  }
  char line[200];
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.positions_mm[i];
    int n = std::snprintf(line, sizeof line, "%.9g%c%.9g%c%.9g", p.x(), sep, p.y(), sep, p.z());
    if (cloud.has_colors()) {
      const Rgb8& c = cloud.colors[i];
      n += std::snprintf(line + n, sizeof line - n, "%c%d%c%d%c%d", sep, c[0], sep, c[1], sep, c[2]);
    }
    if (cloud.has_normals()) {
      const Eigen::Vector3f& v = cloud.normals[i];
      n += std::snprintf(line + n, sizeof line - n, "%c%.6g%c%.6g%c%.6g", sep, v.x(), sep, v.y(), sep, v.z());
    }
    out.append(line, n);
    out += '\n';
    if (out.size() > (1 << 16)) { file.Write(out); out.clear(); }
  }
  file.Write(out);
  file.Commit();
}

}  // namespace colorscan::core
