// The soak test (docs/reliability.md, "Soak"): a long simulated session of 120 frames, scanned
// on a lower-resolution simulated rig through the real scan and merge code, in batches of 12
// (each batch: open the rig, scan a project, merge it, save the model, reopen the project and
// the model). Memory (VmRSS) and open file descriptors are read after the first batch (the
// warm-up: caches, thread pools and allocator arenas fill) and after the last, and must stay
// flat. Label `soak`: not in the default test run (`ctest --preset soak` runs it).
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/log/session_log.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kBatches = 10;
constexpr int kFramesPerBatch = 12;  // frames 0-4 upright, 5-7 flipped, 8-11 upright again
constexpr int kStride = 4;           // every 4th of the 390 laser steps: 98 laser pictures a frame
// After the warm-up, what the remaining 9 batches (108 frames) may add to the resident memory.
// A frame is ~11 000 points (~0.5 MB as a cloud) and 99 pictures of 640x512 (0.33 MB each): a
// leaked picture per frame would add ~35 MB, a leaked frame cloud per frame ~50 MB.
constexpr double kMaxRssGrowthMb = 16.0;

// The default simulated rig at half the resolution in each direction (the same field of view:
// pixels twice as large), so a frame renders four times faster; the laser line twice as wide,
// so it stays about 1 px wide in the picture as on the full-size rig (narrower, the extractor
// finds a tenth of the points and frames no longer register).
constexpr const char* kSoakRig = R"({
  "format": "colorscan-rig", "version": 1, "name": "sim-soak",
  "camera": { "backend": "sim", "width_px": 640, "height_px": 512, "pixel_um": 10.6 },
  "laser": { "backend": "sim", "line_sigma_mm": 0.3 }
})";

double ResidentMb() {
  malloc_trim(0);  // freed memory back to the system: what stays is live or fragmented
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  ADD_FAILURE() << "no VmRSS in /proc/self/status";
  return 0;
}

int OpenFileDescriptors() {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator("/proc/self/fd")) ++count;
  return count - 1;  // the iterator's own
}

struct BatchFigures {
  int frames_scanned = 0, frames_registered = 0;
  std::size_t model_points = 0;
};

// One batch as an operator's session: open the rig, scan, merge, save, reopen.
BatchFigures ScanMergeReopen(const std::string& rig_file, const std::string& project, unsigned seed) {
  hw::Rig rig = hw::OpenRig(rig_file, {"", seed});
  PrepareOutputDirectory(project, false);
  core::log::AddProjectLog(project);
  ScanOptions scan;
  scan.frames = kFramesPerBatch;
  scan.project_dir = project;
  scan.frame.step_stride = kStride;
  scan.plan = {kFramesPerBatch, kStride, seed, "", false};
  core::SilentProgress progress;
  ScanProject(rig, rig.simulation->true_calibration(), rig_file, "simulator truth", scan, progress);

  MergeOptions merge;
  merge.project_dir = project;
  merge.allow_unregistered = true;  // a soak measures resources; registration has its own tests
  const MergeResult merged = RunMerge(merge, progress);

  BatchFigures figures;
  const ProjectManifest reopened = ReadManifest(project);
  figures.frames_scanned = int(reopened.frames.size());
  for (bool r : merged.registration.registered) figures.frames_registered += r;
  figures.model_points = core::ReadModel(merged.model_path).size();
  EXPECT_EQ(figures.model_points, merged.model_points) << project;
  return figures;
}

TEST(Soak, MemoryAndOpenFilesStayFlatOver120FramesScannedMergedSavedAndReopened) {
  const std::string root = (fs::temp_directory_path() / ("colorscan_soak_" + std::to_string(::getpid()))).string();
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string rig_file = root + "/sim-soak.json";
  core::WriteFileAtomically(rig_file, kSoakRig);

  const auto start = std::chrono::steady_clock::now();
  const double rss_start = ResidentMb();
  const int fds_start = OpenFileDescriptors();
  core::log::StartSessionLog("colorscan-soak", root + "/logs");  // the devices log every step
  double rss_warm = 0;
  int fds_warm = 0, frames = 0;
  for (int batch = 0; batch < kBatches; ++batch) {
    const std::string project = root + "/batch_" + std::to_string(batch);
    const BatchFigures f = ScanMergeReopen(rig_file, project, unsigned(batch + 1));
    EXPECT_EQ(f.frames_scanned, kFramesPerBatch) << project;
    EXPECT_GT(f.model_points, 0u) << project;
    frames += f.frames_scanned;
    fs::remove_all(project + "/frames");  // disk stays small; the model and logs stay
    const double rss = ResidentMb();
    const int fds = OpenFileDescriptors();
    std::cout << "soak batch " << batch << ": " << frames << " frames, " << f.frames_registered << "/"
              << kFramesPerBatch << " registered, model " << f.model_points << " points, RSS " << rss << " MB, "
              << fds << " open files" << std::endl;
    if (batch == 0) rss_warm = rss, fds_warm = fds;
  }
  const double rss_end = ResidentMb();
  const int fds_end = OpenFileDescriptors();
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60.0;
  std::cout << "soak: " << frames << " frames in " << minutes << " min; RSS start " << rss_start << " MB, after warm-up "
            << rss_warm << " MB, end " << rss_end << " MB; open files start " << fds_start << ", after warm-up "
            << fds_warm << ", end " << fds_end << "\n";
  RecordProperty("frames", frames);
  RecordProperty("minutes", std::to_string(minutes));
  RecordProperty("rss_mb_start_warm_end", std::to_string(rss_start) + " " + std::to_string(rss_warm) + " " +
                                              std::to_string(rss_end));
  RecordProperty("fds_start_warm_end", std::to_string(fds_start) + " " + std::to_string(fds_warm) + " " +
                                           std::to_string(fds_end));

  EXPECT_GE(frames, 100);
  EXPECT_LT(rss_end - rss_warm, kMaxRssGrowthMb) << "resident memory grew after the warm-up";
  EXPECT_LE(fds_end, fds_warm) << "file descriptors leaked";
  // Open between batches: the session log and the current project's copy of it, nothing else.
  EXPECT_LE(fds_warm, fds_start + 2) << "more files stayed open than the session log's two";
  core::log::EndSessionLog();
  EXPECT_EQ(OpenFileDescriptors(), fds_start) << "the session log's files stay open after it ended";
  fs::remove_all(root);
}

}  // namespace
}  // namespace colorscan::app
