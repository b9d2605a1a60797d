#include "app/project/raw_frame_file.h"

#include <cstring>

#include <nlohmann/json.hpp>

#include "core/common/errors.h"
#include "core/image/png_codec.h"
#include "core/io/atomic_writer.h"
#include "core/io/mapped_file.h"

namespace colorscan::app {
namespace {

using Json = nlohmann::json;
constexpr std::string_view kMagic = "colorscan-raw\n";
constexpr int kRawVersion = 1;

std::string FormatName(core::PixelFormat f) {
  switch (f) {
    case core::PixelFormat::kMono8: return "mono8";
    case core::PixelFormat::kBayerRG8: return "bayer_rg8";
    case core::PixelFormat::kRgb8: return "rgb8";
  }
  return "?";
}

core::PixelFormat FormatNamed(const std::string& name, const std::string& path) {
  if (name == "mono8") return core::PixelFormat::kMono8;
  if (name == "bayer_rg8") return core::PixelFormat::kBayerRG8;
  if (name == "rgb8") return core::PixelFormat::kRgb8;
  throw core::InputError(path + ": unknown pixel format '" + name + "'");
}

// Reads the sections of the file in order, each checked against the end.
class Sections {
 public:
  Sections(std::string_view bytes, std::size_t pos, const std::string& path) : bytes_(bytes), pos_(pos), path_(path) {}
  std::string_view Take(std::size_t n) {
    if (n > bytes_.size() - pos_) throw core::InputError(path_ + ": the raw frame file is truncated at byte " + std::to_string(pos_));
    const std::string_view part = bytes_.substr(pos_, n);
    pos_ += n;
    return part;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  const std::string& path_;
};

}  // namespace

void RawFrameRecorder::SetColor(const hw::Picture& picture) {
  color_format_ = picture.format;
  color_png_ = core::EncodePng(picture.image);
}

void RawFrameRecorder::AddLaser(int step, const hw::Picture& picture) {
  laser_format_ = picture.format;
  width_px_ = picture.image.width;
  height_px_ = picture.image.height;
  core::LineRegion region = core::CutLineRegion(picture.image, options_);
  lasers_.push_back({step, region.fill_dn, std::move(region.start_px), region.window_px, core::EncodePng(region.strip)});
}

std::size_t RawFrameRecorder::compressed_bytes() const {
  std::size_t bytes = color_png_.size();
  for (const Laser& l : lasers_) bytes += l.png.size() + 2 * l.start_px.size();
  return bytes;
}

void RawFrameRecorder::Write(const std::string& path) const {
  Json pictures = Json::array();
  for (const Laser& l : lasers_)
    pictures.push_back({{"step", l.step}, {"fill_dn", l.fill_dn}, {"window_px", l.window_px}, {"bytes", l.png.size()}});
  const Json header = {{"version", kRawVersion},
                       {"color", {{"format", FormatName(color_format_)}, {"bytes", color_png_.size()}}},
                       {"laser", {{"format", FormatName(laser_format_)}, {"width", width_px_}, {"height", height_px_},
                                  {"pictures", pictures}}}};
  const std::string text = header.dump();
  const auto length = static_cast<std::uint32_t>(text.size());
  core::AtomicFileWriter file(path);
  file.Write(kMagic);
  file.Write(std::string_view(reinterpret_cast<const char*>(&length), 4));
  file.Write(text);
  file.Write(color_png_);
  for (const Laser& l : lasers_) {
    file.Write(std::string_view(reinterpret_cast<const char*>(l.start_px.data()), 2 * l.start_px.size()));
    file.Write(l.png);
  }
  file.Commit();
}

void ReadRawFrame(const std::string& path, const RawFrameCallbacks& callbacks) {
  const core::MappedFile file(path);
  const std::string_view bytes = file.bytes();
  if (bytes.substr(0, kMagic.size()) != kMagic) throw core::InputError(path + ": not a colorscan raw frame file");
  Sections sections(bytes, kMagic.size(), path);
  std::uint32_t length = 0;
  std::memcpy(&length, sections.Take(4).data(), 4);
  Json header;
  try {
    header = Json::parse(sections.Take(length));
    if (header.at("version").get<int>() != kRawVersion)
      throw core::InputError(path + ": raw frame version " + header.at("version").dump() + ", expected 1");
    const Json& color = header.at("color");
    const core::Image8 color_picture = core::DecodePng(sections.Take(color.at("bytes").get<std::size_t>()), path);
    if (callbacks.color) callbacks.color(color_picture, FormatNamed(color.at("format").get<std::string>(), path));
    const Json& laser = header.at("laser");
    const core::PixelFormat format = FormatNamed(laser.at("format").get<std::string>(), path);
    core::LineRegion region;
    region.width_px = laser.at("width").get<int>();
    region.height_px = laser.at("height").get<int>();
    if (region.height_px < 0 || region.height_px > (1 << 15)) throw core::InputError(path + ": a bad picture height");
    for (const Json& p : laser.at("pictures")) {
      region.fill_dn = p.at("fill_dn").get<std::uint8_t>();
      region.window_px = p.at("window_px").get<int>();
      region.start_px.resize(std::size_t(region.height_px / 2));
      std::memcpy(region.start_px.data(), sections.Take(2 * region.start_px.size()).data(), 2 * region.start_px.size());
      region.strip = core::DecodePng(sections.Take(p.at("bytes").get<std::size_t>()), path);
      if (region.strip.empty()) region.strip = core::Image8(region.window_px, 0, 1);
      const core::Image8 picture = core::RestorePicture(region);
      if (callbacks.laser) callbacks.laser(p.at("step").get<int>(), picture, format);
    }
  } catch (const Json::exception& e) {
    throw core::InputError(path + ": a damaged raw frame header: " + e.what());
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    throw core::InputError(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
}

}  // namespace colorscan::app
