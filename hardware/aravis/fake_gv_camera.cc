#include "hardware/aravis/fake_gv_camera.h"

#include <arv.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "core/common/errors.h"

namespace colorscan::hw::aravis {
namespace {

// A second fake on a busy port starts without serving anything (HARDWARE-NOTES.md): check
// that UDP 3956 is free on the address first.
bool GvcpPortFree(const std::string& address) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(3956);
  ::inet_pton(AF_INET, address.c_str(), &a.sin_addr);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return free;
}

int BytesPerPixel(ArvPixelFormat format) { return format == ARV_PIXEL_FORMAT_RGB_8_PACKED ? 3 : 1; }

extern "C" void FillFromSource(ArvBuffer* buffer, void* data, guint32 exposure_us, guint32, ArvPixelFormat format) {
  const auto& source = *static_cast<const PictureSource*>(data);
  const int width = int(arv_buffer_get_image_width(buffer));
  const int height = int(arv_buffer_get_image_height(buffer));
  // arv_buffer_get_data reports the received size (0 while the fake fills the buffer), not the
  // allocated one; the fake allocates width x height x bytes per pixel and sends all of it.
  auto* bytes = static_cast<std::uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, nullptr)));
  if (!bytes) return;
  const std::size_t size = std::size_t(width) * height * BytesPerPixel(format);
  const std::string format_name = format == ARV_PIXEL_FORMAT_BAYER_RG_8    ? "BayerRG8"
                                  : format == ARV_PIXEL_FORMAT_RGB_8_PACKED ? "RGB8"
                                  : format == ARV_PIXEL_FORMAT_MONO_8       ? "Mono8"
                                                                            : "other";
  core::Image8 picture;
  try {
    picture = source(width, height, format_name, double(exposure_us));
  } catch (...) {
    // An exception must not cross into Aravis's C thread; a black picture is sent instead.
  }
  const std::size_t n = std::min(size, picture.pixels.size());
  std::memcpy(bytes, picture.pixels.data(), n);
  std::memset(bytes + n, 0, size - n);
}

}  // namespace

struct FakeGvCamera::Handles {
  ArvGvFakeCamera* camera = nullptr;
};

FakeGvCamera::FakeGvCamera(FakeGvCameraOptions options)
    : options_(std::move(options)), h_(std::make_unique<Handles>()) {
  if (!GvcpPortFree(options_.address))
    throw core::RuntimeError("fake camera: UDP port 3956 on " + options_.address +
                             " is taken (another camera simulator is running) or the address is not local");
  h_->camera = arv_gv_fake_camera_new_full(options_.address.c_str(), options_.serial.c_str(), nullptr);
  if (!h_->camera || !arv_gv_fake_camera_is_running(h_->camera)) {
    if (h_->camera) g_object_unref(h_->camera);
    throw core::RuntimeError("fake camera: cannot serve on " + options_.address);
  }
  if (options_.lost_packet_ratio > 0) g_object_set(h_->camera, "gvsp-lost-ratio", options_.lost_packet_ratio, nullptr);
  ArvFakeCamera* fake = arv_gv_fake_camera_get_fake_camera(h_->camera);
  arv_fake_camera_set_trigger_frequency(fake, options_.trigger_poll_hz);
  if (options_.source) arv_fake_camera_set_fill_pattern(fake, FillFromSource, &options_.source);
}

FakeGvCamera::~FakeGvCamera() { g_object_unref(h_->camera); }

}  // namespace colorscan::hw::aravis
