// Bad input everywhere (docs/reliability.md, "Bad input tried"): every option of every
// colorscan-cli command and the rig and calibration files they read, given out of range, of the
// wrong type, missing, or huge. Each must exit 2 with a message naming what is wrong, write
// nothing, and leave what was there untouched. One table; docs/reliability.md lists it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <map>

#include "core/io/atomic_file.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* arguments;  // after colorscan-cli; @ is replaced by the test's folder
  const char* message;    // a part of the message on stderr that names what is wrong
};

// Files the table refers to (@/NAME), written once per run.
const std::pair<const char*, const char*> kFiles[] = {
    {"not_json.json", "{ \"format\": \"colorscan-rig\", "},
    {"rig_width_text.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"sim","width_px":"big"}})"},
    {"rig_width_huge.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"sim","width_px":100000}})"},
    {"rig_width_odd.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"sim","width_px":641}})"},
    {"rig_typo.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"sim","widht_px":640}})"},
    {"rig_version.json", R"({"format":"colorscan-rig","version":2})"},
    {"rig_no_format.json", R"({"version":1})"},
    {"rig_steps_zero.json", R"({"format":"colorscan-rig","version":1,"stepper":{"backend":"sim","step_count":0}})"},
    {"rig_sigma_negative.json", R"({"format":"colorscan-rig","version":1,"laser":{"backend":"sim","line_sigma_mm":-1}})"},
    {"rig_distortion_short.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"sim","distortion":[0.1]}})"},
    {"rig_mixed.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"aravis","address":"127.0.0.1"},"laser":{"backend":"sim"}})"},
    {"rig_no_address.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"aravis"}})"},
    {"rig_exposure_huge.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"aravis","address":"127.0.0.1","exposure_us":1e12}})"},
    {"rig_line_text.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"aravis","address":"127.0.0.1"},"laser":{"backend":"gpio","enable":{"chip":"gpiochip0","line":"seven"}}})"},
    {"rig_watchdog_short.json", R"({"format":"colorscan-rig","version":1,"camera":{"backend":"aravis","address":"127.0.0.1"},"safety":{"watchdog_ms":500}})"},
    {"cal_not_json.json", "[1, 2"},
    {"cal_empty.json", "{}"},
    {"cal_k_text.json", R"({"format":"colorscan-calibration","version":1,"camera":{"image_size":[1280,1024],"K":"big"}})"},
    {"cal_size_negative.json", R"({"format":"colorscan-calibration","version":1,"camera":{"image_size":[-5,1024]}})"},
    {"model.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n"},
    {"truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nend_header\nabcd"},
    {"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n"},
    {"banana.xyz", "1 2 3\n4 5 banana\n"},
    {"existing.obj", "keep me\n"},
    {"full/keep.txt", "keep me\n"},
};

const BadInput kBadInputs[] = {
    // scan
    {"scan --frames 0 --out @/p", "--frames"},
    {"scan --frames 1001 --out @/p", "--frames"},
    {"scan --frames many --out @/p", "--frames"},
    {"scan --frames 99999999999999999999 --out @/p", "--frames"},
    {"scan --stride 0 --out @/p", "--stride"},
    {"scan --stride 65 --out @/p", "--stride"},
    {"scan --seed -1 --out @/p", "--seed"},
    {"scan --seed ten --out @/p", "--seed"},
    {"scan --frames", "--frames"},
    {"scan", "--out is required"},
    {"scan --bogus --out @/p", "--bogus"},
    {"scan --rig nowhere --out @/p", "nowhere"},
    {"scan --rig @/no_such_rig.json --out @/p", "no_such_rig.json"},
    {"scan --rig @/not_json.json --out @/p", "not_json.json"},
    {"scan --rig @/rig_width_text.json --out @/p", "camera.width_px"},
    {"scan --rig @/rig_width_huge.json --out @/p", "camera.width_px"},
    {"scan --rig @/rig_width_odd.json --out @/p", "camera.width_px"},
    {"scan --rig @/rig_typo.json --out @/p", "camera.widht_px"},
    {"scan --rig @/rig_version.json --out @/p", "version"},
    {"scan --rig @/rig_no_format.json --out @/p", "format"},
    {"scan --rig @/rig_steps_zero.json --out @/p", "stepper.step_count"},
    {"scan --rig @/rig_sigma_negative.json --out @/p", "laser.line_sigma_mm"},
    {"scan --rig @/rig_distortion_short.json --out @/p", "camera.distortion"},
    {"scan --rig @/rig_mixed.json --out @/p", "laser.backend"},
    {"scan --rig @/rig_no_address.json --out @/p", "camera.address"},
    {"scan --rig @/rig_exposure_huge.json --out @/p", "camera.exposure_us"},
    {"scan --rig @/rig_line_text.json --out @/p", "laser.enable.line"},
    {"scan --rig @/rig_watchdog_short.json --out @/p", "safety.watchdog_ms"},
    {"scan --calibration @/no_such_cal.json --out @/p", "no_such_cal.json"},
    {"scan --calibration @/cal_not_json.json --out @/p", "cal_not_json.json"},
    {"scan --calibration @/cal_empty.json --out @/p", "format"},
    {"scan --calibration @/cal_k_text.json --out @/p", "camera.K"},
    {"scan --calibration @/cal_size_negative.json --out @/p", "camera.image_size"},
    {"scan --object @/no_such_object.ply --out @/p", "--object"},
    {"scan --out @/full", "not empty"},
    {"scan --resume @/no_such_project", "no_such_project"},
    {"scan --resume @/full", "project.json"},
    {"scan --resume @/full --frames 3", "--frames"},
    // merge
    {"merge @/no_such_project", "no such folder"},
    {"merge @/full", "project.json"},
    {"merge", "PROJECT"},
    {"merge @/full --color-weight 1.5", "--color-weight"},
    {"merge @/full --color-weight heavy", "--color-weight"},
    {"merge @/full --min-overlap 0", "--min-overlap"},
    {"merge @/full --mesh-voxel 0", "--mesh-voxel"},
    {"merge @/full --mesh-voxel 1e300", "--mesh-voxel"},
    {"merge @/full --target-faces -5", "--target-faces"},
    {"merge @/full --max-hole-edges -1", "--max-hole-edges"},
    // export, info
    {"export @/no_such.ply --out @/e.obj", "no_such.ply"},
    {"export @/model.ply --out @/e.obj --up x", "--up"},
    {"export @/model.ply --out @/e.bogus", "bogus"},
    {"export @/model.ply --out @/e.obj --format bogus", "bogus"},
    {"export @/model.ply --out @/existing.obj", "--force"},
    {"export @/truncated.ply --out @/e.obj", "truncated.ply"},
    {"export @/huge.ply --out @/e.obj", "huge.ply"},
    {"export @/banana.xyz --out @/e.obj", "banana.xyz"},
    {"info @/no_such.ply", "no_such.ply"},
    {"info @/truncated.ply", "truncated.ply"},
    {"info @/huge.ply", "huge.ply"},
    {"info @/cal_k_text.json", "camera.K"},
    {"info @/full", "project.json"},
    // capture, rig, devices
    {"capture --rig sim --count 0 --out @/c", "--count"},
    {"capture --rig sim --count 100001 --out @/c", "--count"},
    {"capture --rig sim --count 1 --laser maybe --out @/c", "--laser"},
    {"capture --rig sim --count 1 --filter half --out @/c", "--filter"},
    {"capture --rig sim --count 1 --timeout-ms -1 --out @/c", "--timeout-ms"},
    {"capture --rig sim --count 1 --out @/full", "not empty"},
    {"capture --rig @/rig_width_huge.json --count 1 --out @/c", "camera.width_px"},
    {"rig check @/rig_typo.json", "camera.widht_px"},
    {"rig check", "RIG"},
    {"rig align sim --seconds 0 --confirm-laser", "--seconds"},
    {"rig align sim --seconds 601 --confirm-laser", "--seconds"},
    {"rig align sim", "--confirm-laser"},
    // calibrate, reprocess, demo, support-bundle
    {"calibrate camera --rig sim --views 0 --out @/cal.json", "--views"},
    {"calibrate camera --rig sim --views 13 --out @/cal.json", "--views"},
    {"calibrate camera --rig sim --target @/no_such_target.json --out @/cal.json", "no_such_target.json"},
    {"calibrate camera --rig sim", "--out"},
    {"calibrate laser --rig sim --calibration @/no_such_cal.json --out @/cal.json", "no_such_cal.json"},
    {"calibrate laser --rig sim --calibration @/cal_k_text.json --out @/cal.json", "camera.K"},
    {"calibrate laser --rig sim --calibration @/cal_k_text.json --stride 0 --out @/cal.json", "--stride"},
    {"reprocess @/no_such_project --calibration @/cal_empty.json", "format"},
    {"reprocess @/no_such_project --calibration @/no_such_cal.json", "no_such_cal.json"},
    {"demo --out @/full", "not empty"},
    {"support-bundle @/no_such_project --out @/b.tar.gz", "no_such_project"},
    {"support-bundle @/full --out @/b.tar.gz", "no project.json (not a colorscan project)"},
    {"nosuchcommand", "nosuchcommand"},
};

class BadInputEverywhere : public ::testing::TestWithParam<BadInput> {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("colorscan_bad_input_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    for (const auto& [name, text] : kFiles) {
      fs::create_directories((dir_ / name).parent_path());
      colorscan::core::WriteFileAtomically((dir_ / name).string(), text);
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // Every file and folder under the test's folder with its contents: what "changes nothing" means.
  static std::map<std::string, std::string> Snapshot() {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      const std::string name = fs::relative(entry.path(), dir_).string();
      if (name == "stdout.txt" || name == "stderr.txt") continue;
      files[name] = entry.is_regular_file() ? colorscan::core::ReadWholeFile(entry.path().string()) : "(folder)";
    }
    return files;
  }

  static fs::path dir_;
};

fs::path BadInputEverywhere::dir_;

TEST_P(BadInputEverywhere, ExitsTwoNamesTheProblemAndChangesNothing) {
  std::string arguments = GetParam().arguments;
  for (std::size_t at = arguments.find('@'); at != std::string::npos; at = arguments.find('@', at))
    arguments.replace(at, 1, dir_.string());
  const auto before = Snapshot();
  // No terminal and no operator (RunCli's stdin is /dev/null): one that waited would hang the test.
  const std::string log_dir = (fs::temp_directory_path() / ("colorscan_bad_input_logs_" + std::to_string(::getpid()))).string();
  const colorscan::testing::CliRun run = colorscan::testing::RunCli(dir_, arguments, "COLORSCAN_LOG_DIR=" + log_dir);
  const std::string& message = run.err;
  ASSERT_FALSE(run.killed_by_signal) << "killed by a signal: " << arguments;
  EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << message;
  EXPECT_NE(message.find(GetParam().message), std::string::npos)
      << arguments << ": the message does not name '" << GetParam().message << "':\n" << message;
  EXPECT_EQ(message.find("terminate called"), std::string::npos) << message;
  EXPECT_EQ(Snapshot(), before) << arguments << ": changed the files";
}

std::string TestName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = std::to_string(info.index) + "_";
  for (const char* c = info.param.arguments; *c && name.size() < 60; ++c)
    name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputEverywhere, ::testing::ValuesIn(kBadInputs), TestName);

}  // namespace
