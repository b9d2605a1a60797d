// The rigs' acceptance limits for the calibration check (hw::Rig::check_limits, the rig file's
// "check_limits"; docs/calibration.md "Acceptance limits"): the simulated rig's follow from its
// noise, a real rig file's are read, a bad one is refused by name.
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/rig_config.h"
#include "hardware/sim/sim_rig_config.h"
#include "hardware/sim/speckle.h"

namespace colorscan::hw {
namespace {

// sim:ideal's ranges are the rig's systematic errors alone; speckle adds depth noise of the
// speckle limit s, and a range less the 0.3 % outliers spans +-2.97 s: PF and F widen by 6 s
// (sim-default.json's comment), PS and SD (averages of thousands of points) stay.
TEST(CheckLimits, TheSimulatedRigsFollowFromItsSpeckleLimit) {
  const sim::SimRigConfig rig = sim::SimRigByName("sim"), ideal = sim::SimRigByName("sim:ideal");
  const double s_mm = sim::RigSpeckleLimit(rig, rig.TrueCalibration()).depth_mm;
  ASSERT_TRUE(rig.check_limits.probing_form_mm && rig.check_limits.flatness_mm);
  ASSERT_TRUE(ideal.check_limits.probing_form_mm && ideal.check_limits.flatness_mm);
  EXPECT_NEAR(*rig.check_limits.probing_form_mm, *ideal.check_limits.probing_form_mm + 6 * s_mm, 0.005);
  EXPECT_NEAR(*rig.check_limits.flatness_mm, *ideal.check_limits.flatness_mm + 6 * s_mm, 0.005);
  EXPECT_EQ(rig.check_limits.probing_size_mm, ideal.check_limits.probing_size_mm);
  EXPECT_EQ(rig.check_limits.sphere_spacing_mm, ideal.check_limits.sphere_spacing_mm);
  EXPECT_EQ(*ideal.check_limits.probing_form_mm, 0.30);
  EXPECT_EQ(*ideal.check_limits.flatness_mm, 0.10);
  // An object or the turntable does not change the rig's limits.
  EXPECT_EQ(sim::SimRigByName("sim:turntable:sphere-bar").check_limits.probing_form_mm, rig.check_limits.probing_form_mm);
  EXPECT_EQ(sim::SimRigByName("sim:ideal:flat-plate").check_limits.flatness_mm, ideal.check_limits.flatness_mm);
}

TEST(CheckLimits, TheOpenedRigCarriesThem) {
  const Rig rig = OpenRig("sim:ideal:sphere-bar");
  ASSERT_TRUE(rig.check_limits.sphere_spacing_mm);
  EXPECT_EQ(*rig.check_limits.sphere_spacing_mm, 0.10);
}

std::string SimRigError(const std::string& limits) {
  try {
    sim::ParseSimRig(R"({"format": "colorscan-rig", "version": 1, "check_limits": )" + limits + "}", "my-rig.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CheckLimits, RigFilesStateThemAndABadOneIsNamed) {
  const sim::SimRigConfig rig = sim::ParseSimRig(
      R"({"format": "colorscan-rig", "version": 1, "check_limits": {"probing_form_mm": 0.8}})", "my-rig.json");
  EXPECT_EQ(*rig.check_limits.probing_form_mm, 0.8);
  EXPECT_EQ(rig.check_limits.flatness_mm, sim::DefaultSimRig().check_limits.flatness_mm);  // the default's, not stated
  EXPECT_NE(SimRigError(R"({"pf_mm": 0.8})").find("check_limits"), std::string::npos);
  EXPECT_NE(SimRigError(R"({"flatness_mm": -1})").find("check_limits.flatness_mm"), std::string::npos);
  EXPECT_NE(SimRigError(R"({"flatness_mm": "0.1"})").find("my-rig.json"), std::string::npos);
  const HardwareRigConfig real = ParseHardwareRig(
      R"({"format": "colorscan-rig", "version": 1, "check_limits": {"sphere_spacing_mm": 0.07, "flatness_mm": 0.05}})",
      "lab.json");
  EXPECT_EQ(*real.check_limits.sphere_spacing_mm, 0.07);
  EXPECT_EQ(*real.check_limits.flatness_mm, 0.05);
  EXPECT_FALSE(real.check_limits.probing_form_mm.has_value());
  try {
    ParseHardwareRig(R"({"format": "colorscan-rig", "version": 1, "check_limits": {"sphere_spacing_mm": 500}})", "lab.json");
    ADD_FAILURE() << "a 500 mm limit was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("check_limits.sphere_spacing_mm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace colorscan::hw
