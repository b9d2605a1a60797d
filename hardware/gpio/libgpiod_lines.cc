#include "hardware/gpio/libgpiod_lines.h"

#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "core/common/errors.h"

namespace colorscan::hw::gpio {
namespace {

std::string Describe(const LineSpec& spec) {
  return spec.role + " (chip " + spec.chip + ", line " + std::to_string(spec.offset) + ")";
}

// A requested line and the chip it holds open; releasing both on destruction.
class GpiodLine {
 public:
  explicit GpiodLine(const LineSpec& spec) : spec_(spec) {
    if (!spec.configured()) throw core::InputError(spec.role + ": no line configured");
    errno = 0;
    chip_ = gpiod_chip_open_lookup(spec.chip.c_str());
    if (!chip_)
      throw core::InputError(Describe(spec) + ": cannot open GPIO chip '" + spec.chip + "': " + std::strerror(errno) +
                             " (gpiodetect lists the chips)");
    line_ = gpiod_chip_get_line(chip_, unsigned(spec.offset));
    if (!line_) {
      const std::string why = std::strerror(errno);
      gpiod_chip_close(chip_);
      throw core::InputError(Describe(spec) + ": the chip has no such line: " + why + " (gpioinfo lists them)");
    }
  }
  ~GpiodLine() {
    if (requested_) gpiod_line_release(line_);
    gpiod_chip_close(chip_);
  }
  GpiodLine(const GpiodLine&) = delete;
  GpiodLine& operator=(const GpiodLine&) = delete;

  int Flags() const { return spec_.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0; }
  void Requested(int rc) {
    if (rc < 0)
      throw core::InputError(Describe(spec_) + ": cannot request the line: " + std::strerror(errno) +
                             " (is another program using it?)");
    requested_ = true;
  }
  gpiod_line* line() { return line_; }
  const LineSpec& spec() const { return spec_; }

 private:
  LineSpec spec_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  bool requested_ = false;
};

class GpiodOutput final : public OutputLine {
 public:
  GpiodOutput(const LineSpec& spec, bool initially_active) : line_(spec) {
    line_.Requested(gpiod_line_request_output_flags(line_.line(), "colorscan", line_.Flags(), initially_active));
  }
  void Set(bool active) override {
    if (gpiod_line_set_value(line_.line(), active ? 1 : 0) < 0)
      throw core::RuntimeError(line_.spec().role + ": setting the GPIO line failed: " + std::strerror(errno));
  }

 private:
  GpiodLine line_;
};

class GpiodInput final : public InputLine {
 public:
  explicit GpiodInput(const LineSpec& spec) : line_(spec) {
    line_.Requested(gpiod_line_request_input_flags(line_.line(), "colorscan", line_.Flags()));
  }
  bool Get() override {
    const int v = gpiod_line_get_value(line_.line());
    if (v < 0) throw core::RuntimeError(line_.spec().role + ": reading the GPIO line failed: " + std::strerror(errno));
    return v == 1;
  }

 private:
  GpiodLine line_;
};

class GpiodProvider final : public LineProvider {
 public:
  std::unique_ptr<OutputLine> Output(const LineSpec& spec, bool initially_active) override {
    return std::make_unique<GpiodOutput>(spec, initially_active);
  }
  std::unique_ptr<InputLine> Input(const LineSpec& spec) override { return std::make_unique<GpiodInput>(spec); }
};

class SteadyClock final : public Clock {
 public:
  std::int64_t NowUs() override {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void SleepUs(std::int64_t us) override {
    if (us > 0) std::this_thread::sleep_for(std::chrono::microseconds(us));
  }
};

}  // namespace

std::shared_ptr<LineProvider> MakeLibgpiodProvider() { return std::make_shared<GpiodProvider>(); }

std::vector<GpioChipInfo> ListGpioChips() {
  std::vector<GpioChipInfo> chips;
  gpiod_chip_iter* iter = gpiod_chip_iter_new();
  if (!iter) return chips;  // no /dev or no chips: nothing to list
  gpiod_chip* chip = nullptr;
  // gpiod_foreach_chip closes each chip when the iteration moves on.
  gpiod_foreach_chip(iter, chip) {
    chips.push_back({gpiod_chip_name(chip), gpiod_chip_label(chip), int(gpiod_chip_num_lines(chip))});
  }
  gpiod_chip_iter_free(iter);
  return chips;
}

std::shared_ptr<Clock> SystemClock() { return std::make_shared<SteadyClock>(); }

}  // namespace colorscan::hw::gpio
